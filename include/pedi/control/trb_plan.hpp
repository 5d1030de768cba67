#pragma once
// A time-stamped NMPC plan and its evaluation at time t as the WBC's reference (the MPC-to-WBC
// hand-over; docs/control.md). The plan's stages are semi-implicit Euler steps, so over stage k
// the acceleration a_k = (v_k+1 - v_k) / dt is constant and v, p follow from it exactly.
#include <Eigen/Core>
#include <vector>

#include "pedi/nmpc/contact_schedule.hpp"
#include "pedi/nmpc/nmpc.hpp"
#include "pedi/wbc/wbc.hpp"

namespace pedi {

struct TrbPlan {
  double t0_s = 0.0;  ///< time of the state x[0] (the NMPC's x0)
  double dt_s = 0.02;
  std::vector<Eigen::VectorXd> x;  ///< N+1 TRB (or TRBO-1D) states
  std::vector<Eigen::VectorXd> u;  ///< N inputs
  std::vector<StageMode> modes;    ///< N stage modes
  /// TRB torso position minus the WBC's tracked torso point when the plan was made (W).
  Eigen::Vector3d torso_point_offset_W = Eigen::Vector3d::Zero();
  /// TRBO-1D plans: the object's slide axis e_o (W); a wheel on the object gets the object's
  /// planned velocity and acceleration as its surface motion.
  Eigen::Vector3d object_axis_W = Eigen::Vector3d::UnitY();
  bool valid = false;

  /// Allocates for horizon N and state/input sizes nx, nu.
  void resize(int N, int nx, int nu);
  int horizon() const { return static_cast<int>(u.size()); }
  /// Copies an NMPC solution and its schedule (sizes must match resize()). No allocation.
  void assign(double t0, double dt, const NmpcSolution& sol, const ContactSchedule& schedule,
              const Eigen::Vector3d& torso_point_offset_W);
  /// Seconds of plan left after t (negative past its end).
  double remaining(double t) const { return t0_s + dt_s * horizon() - t; }
};

/// Evaluates the plan at time t (clamped to the plan's span) into the WBC reference: torso pose,
/// twist and feed-forward accelerations, wheel centres, contact forces and modes, and (TRBO-1D)
/// the surface motion under a wheel on the object. The wheel contact heights are left as they
/// are in `ref`. No allocation.
void wbcReferenceFromPlan(const TrbPlan& plan, double t, WbcReference& ref);

}  // namespace pedi
