#include "pedi/planner/plan_lifting.hpp"

#include <cmath>

#include "pedi/model/trb_index.hpp"
#include "pedi/model/trb_model.hpp"

namespace pedi {

Eigen::Vector3d SagittalFrame::heading() const {
  return Eigen::Vector3d(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
}
Eigen::Vector3d SagittalFrame::lateral() const {
  return Eigen::Vector3d(-std::sin(yaw_rad), std::cos(yaw_rad), 0.0);
}

std::string liftScootingPlan(const ScootingPlan& plan, const ScootingProblem& problem,
                             const SagittalFrame& frame, NmpcModel model, double t0_s,
                             NmpcTrajectory& out) {
  namespace sg = sagittal;
  if (!plan.ok()) return "the plan is not solved";
  const int K = plan.numIntervals();
  if (K < 1 || plan.x.rows() != sg::kNx || plan.x.cols() != K + 1 || plan.u.rows() != sg::kNu ||
      plan.t.size() != K + 1 || static_cast<int>(plan.slip.size()) != K ||
      static_cast<int>(plan.on_object.size()) != K || problem.numIntervals() != K)
    return "plan and problem sizes disagree";
  if (!frame.origin_W.allFinite() || !std::isfinite(frame.yaw_rad)) return "frame not finite";
  const bool trbo = model == NmpcModel::Trbo1d;
  const TrbParams& p = problem.params;
  const Eigen::Vector3d h = frame.heading(), l = frame.lateral(), ez = Eigen::Vector3d::UnitZ();
  if (trbo && (p.object_axis_W - h).norm() > 1e-9)
    return "the heading is not the object's slide axis";
  // Each wheel's lateral place relative to the torso COM, from the balanced stance.
  const Eigen::Matrix<double, trb::kNx, 1> stance = trbStandingState(p);
  double lateral_m[2];
  for (int i = 0; i < 2; ++i)
    lateral_m[i] = stance[trb::wheelPos(i) + 1] - stance[trb::kTorsoPos + 1];

  const int nq = trbo ? trbo1d::kNq : trb::kNq, nx = 2 * nq;
  const int nu = trbo ? trbo1d::kNu : trb::kNu;
  out.t.resize(static_cast<std::size_t>(K + 1));
  out.x.assign(static_cast<std::size_t>(K + 1), Eigen::VectorXd::Zero(nx));
  out.u.assign(static_cast<std::size_t>(K), Eigen::VectorXd::Zero(nu));
  out.modes.assign(static_cast<std::size_t>(K), StageMode{});
  for (int k = 0; k <= K; ++k) {
    out.t[static_cast<std::size_t>(k)] = t0_s + plan.t[k];
    const auto xs = plan.x.col(k);
    Eigen::VectorXd& x = out.x[static_cast<std::size_t>(k)];
    x.segment<3>(trb::kTorsoPos) = frame.origin_W + xs[sg::kTorsoX] * h + xs[sg::kTorsoZ] * ez;
    x.segment<3>(trb::kTorsoEuler) = Eigen::Vector3d(0.0, xs[sg::kPitch], frame.yaw_rad);
    x.segment<3>(nq + trb::kTorsoPos) =
        xs[sg::kVel + sg::kTorsoX] * h + xs[sg::kVel + sg::kTorsoZ] * ez;
    x[nq + trb::kTorsoEuler + 1] = xs[sg::kVel + sg::kPitch];
    for (int i = 0; i < 2; ++i) {
      x.segment<3>(trb::wheelPos(i)) =
          frame.origin_W + xs[sg::kWheelX] * h + lateral_m[i] * l + xs[sg::kWheelZ] * ez;
      x[trb::wheelAngle(i)] = xs[sg::kWheelAngle];
      x.segment<3>(nq + trb::wheelPos(i)) =
          xs[sg::kVel + sg::kWheelX] * h + xs[sg::kVel + sg::kWheelZ] * ez;
      x[nq + trb::wheelAngle(i)] = xs[sg::kVel + sg::kWheelAngle];
    }
    if (trbo) {
      x[trbo1d::kObjectPos] = p.object_axis_W.dot(frame.origin_W) + xs[sg::kObjectX];
      x[nq + trbo1d::kObjectPos] = xs[sg::kVel + sg::kObjectX];
    }
  }
  int k = 0;
  for (const ScootingPhase& ph : problem.phases) {
    for (int j = 0; j < ph.intervals; ++j, ++k) {
      const auto us = plan.u.col(k);
      Eigen::VectorXd& u = out.u[static_cast<std::size_t>(k)];
      for (int i = 0; i < 2; ++i) {
        u.segment<3>(trb::legForce(i)) = 0.5 * (us[sg::kForceX] * h + us[sg::kForceZ] * ez);
        u[trb::wheelTorque(i)] = 0.5 * us[sg::kTorque];
        u.segment<3>(trb::grf(i)) = 0.5 * (us[sg::kGrfX] * h + us[sg::kGrfZ] * ez);
      }
      if (trbo) u[trbo1d::kObjectFriction] = us[sg::kObjectFriction];
      StageMode& m = out.modes[static_cast<std::size_t>(k)];
      const bool on = plan.on_object[static_cast<std::size_t>(k)];
      m.wheel = {on ? ContactMode::Object : ContactMode::Swing,
                 on ? ContactMode::Object : ContactMode::Swing};
      m.object =
          trbo && plan.slip[static_cast<std::size_t>(k)] ? ObjectMode::Slip : ObjectMode::Stick;
      m.slide_direction = ph.slip_direction;
    }
  }
  return "";
}

Eigen::Matrix<double, 14, 1> sagittalStateOf(const Eigen::Ref<const Eigen::VectorXd>& x,
                                             const SagittalFrame& frame) {
  namespace sg = sagittal;
  constexpr int nq = trbo1d::kNq;
  const Eigen::Vector3d h = frame.heading();
  Eigen::Matrix<double, 14, 1> xs = Eigen::Matrix<double, 14, 1>::Zero();
  if (x.size() != trbo1d::kNx) return xs * NAN;
  const Eigen::Vector3d pt = x.segment<3>(trb::kTorsoPos) - frame.origin_W;
  const Eigen::Vector3d pw =
      0.5 * (x.segment<3>(trb::wheelPos(0)) + x.segment<3>(trb::wheelPos(1))) - frame.origin_W;
  const Eigen::Vector3d vt = x.segment<3>(nq + trb::kTorsoPos);
  const Eigen::Vector3d vw =
      0.5 * (x.segment<3>(nq + trb::wheelPos(0)) + x.segment<3>(nq + trb::wheelPos(1)));
  xs[sg::kTorsoX] = h.dot(pt);
  xs[sg::kTorsoZ] = pt.z();
  xs[sg::kPitch] = x[trb::kTorsoEuler + 1];
  xs[sg::kWheelX] = h.dot(pw);
  xs[sg::kWheelZ] = pw.z();
  xs[sg::kWheelAngle] = 0.5 * (x[trb::wheelAngle(0)] + x[trb::wheelAngle(1)]);
  xs[sg::kObjectX] = x[trbo1d::kObjectPos] - h.dot(frame.origin_W);
  xs[sg::kVel + sg::kTorsoX] = h.dot(vt);
  xs[sg::kVel + sg::kTorsoZ] = vt.z();
  xs[sg::kVel + sg::kPitch] = x[nq + trb::kTorsoEuler + 1];
  xs[sg::kVel + sg::kWheelX] = h.dot(vw);
  xs[sg::kVel + sg::kWheelZ] = vw.z();
  xs[sg::kVel + sg::kWheelAngle] = 0.5 * (x[nq + trb::wheelAngle(0)] + x[nq + trb::wheelAngle(1)]);
  xs[sg::kVel + sg::kObjectX] = x[nq + trbo1d::kObjectPos];
  return xs;
}

}  // namespace pedi
