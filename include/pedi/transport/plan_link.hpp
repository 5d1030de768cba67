#pragma once
// The NMPC -> WBC hand-over of a TrbPlan when the two run in different processes. (In one
// process LocomotionController hands the plan over through its own lock-free buffer.)
#include "pedi/control/trb_plan.hpp"
#include "pedi/transport/link_status.hpp"

namespace pedi::transport {

class PlanPublisher {
 public:
  virtual ~PlanPublisher() = default;
  virtual bool publishPlan(const TrbPlan& plan) noexcept = 0;
  virtual const LinkStats& stats() const = 0;
};

class PlanSubscriber {
 public:
  virtual ~PlanSubscriber() = default;
  /// The latest plan into `plan`, which must be sized (TrbPlan::resize) as the publisher's;
  /// plans of another size are rejected.
  virtual ReceiveStatus receivePlan(TrbPlan& plan) noexcept = 0;
  virtual const LinkStats& stats() const = 0;
};

}  // namespace pedi::transport
