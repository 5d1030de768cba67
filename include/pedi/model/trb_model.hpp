#pragma once
// The TRB / TRBO-1D / planar TRBO models as Eigen objects (see docs/model.md).
//
//   pedi::TrbModel trb(pedi::TrbParams::tron1());
//   pedi::TrbModel::State x = pedi::trbStandingState(trb.params());
//   auto x_next = trb.step(x, u, 0.02);

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "pedi/generated/frontal.hpp"
#include "pedi/generated/sagittal.hpp"
#include "pedi/generated/trb.hpp"
#include "pedi/generated/trbo1d.hpp"
#include "pedi/model/generated_model.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/model/wheel_contact.hpp"

namespace pedi {

#define PEDI_MODEL_TRAITS(Struct, prefix, nq, name)                                              \
  struct Struct {                                                                                \
    static constexpr int kNq = nq, kNx = 2 * nq, kNu = generated::prefix##_nu;                   \
    static constexpr const char* kName = name;                                                   \
    static void qdd(const double* x, const double* u, const double* p, double* o) {              \
      generated::prefix##_qdd(x, u, p, o);                                                       \
    }                                                                                            \
    static void qddJac(const double* x, const double* u, const double* p, double* o, double* dx, \
                       double* du) {                                                             \
      generated::prefix##_qdd_jac(x, u, p, o, dx, du);                                           \
    }                                                                                            \
    static void step(const double* x, const double* u, const double* p, double dt, double* o) {  \
      generated::prefix##_step(x, u, p, dt, o);                                                  \
    }                                                                                            \
    static void stepJac(const double* x, const double* u, const double* p, double dt, double* o, \
                        double* A, double* B) {                                                  \
      generated::prefix##_step_jac(x, u, p, dt, o, A, B);                                        \
    }                                                                                            \
  };
PEDI_MODEL_TRAITS(TrbTraits, trb, trb::kNq, "TrbModel")
PEDI_MODEL_TRAITS(Trbo1dTraits, trbo1d, trbo1d::kNq, "Trbo1dModel")
PEDI_MODEL_TRAITS(SagittalTraits, sagittal, sagittal::kNq, "SagittalTrboModel")
PEDI_MODEL_TRAITS(FrontalTraits, frontal, frontal::kNq, "FrontalTrboModel")
#undef PEDI_MODEL_TRAITS

/// Adds wheel-contact kinematics to the 3D models (TRB and TRBO-1D).
template <class Traits, auto ContactKinematics>
class WheeledModel : public GeneratedModel<Traits> {
 public:
  using Base = GeneratedModel<Traits>;
  using Base::Base;
  static constexpr int kContactBlock = 19;  ///< values per wheel in *_contact_kinematics

  /// Contact kinematics of wheel i (0 left, 1 right).
  WheelContactFrame contact(const Eigen::Ref<const Eigen::VectorXd>& x, int i) const {
    detail::requireSize(x, Base::kNx, Traits::kName, "state x");
    detail::requireFinite(x.data(), Base::kNx, Traits::kName, "x");
    if (i != 0 && i != 1) throw std::invalid_argument("wheel index must be 0 (left) or 1 (right)");
    double out[2 * kContactBlock];
    ContactKinematics(x.data(), this->p_, out);
    const double* o = out + kContactBlock * i;
    WheelContactFrame c;
    c.axis = Eigen::Map<const Eigen::Vector3d>(o);
    c.R_world_contact = Eigen::Map<const Eigen::Matrix3d>(o + 3);
    c.p_contact_world = Eigen::Map<const Eigen::Vector3d>(o + 12);
    c.v_contact_world = Eigen::Map<const Eigen::Vector3d>(o + 15);
    c.hip_roll_rad = o[18];
    return c;
  }
};

using TrbModel = WheeledModel<TrbTraits, &generated::trb_contact_kinematics>;
using Trbo1dModel = WheeledModel<Trbo1dTraits, &generated::trbo1d_contact_kinematics>;
using SagittalTrboModel = GeneratedModel<SagittalTraits>;
using FrontalTrboModel = GeneratedModel<FrontalTraits>;

/// A balanced TRB state standing still on flat ground: the legs at their stance geometry
/// (TrbParams::wheel_centre_stance_B), the torso pitched so that its COM is directly above the
/// mean wheel centre, wheels touching z = 0, zero rates.
Eigen::Matrix<double, trb::kNx, 1> trbStandingState(
    const TrbParams& p, double yaw_rad = 0.0,
    const Eigen::Vector2d& xy_world = Eigen::Vector2d::Zero());

}  // namespace pedi
