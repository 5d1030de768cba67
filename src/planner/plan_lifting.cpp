#include "pedi/planner/plan_lifting.hpp"

#include <cmath>

#include "pedi/model/trb_index.hpp"
#include "pedi/model/trb_model.hpp"
#include "pedi/planner/lateral_slide_planner.hpp"

namespace pedi {

Eigen::Vector3d SagittalFrame::heading() const {
  return Eigen::Vector3d(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
}
Eigen::Vector3d SagittalFrame::lateral() const {
  return Eigen::Vector3d(-std::sin(yaw_rad), std::cos(yaw_rad), 0.0);
}

namespace {
// Why `plan` (nx states, nu inputs, `intervals` of its problem) cannot be lifted in `frame`,
// or nullptr.
const char* unliftable(const PlanarPlan& plan, int nx, int nu, int intervals,
                       const SagittalFrame& frame) {
  if (!plan.ok()) return "the plan is not solved";
  const int K = plan.numIntervals();
  if (K < 1 || plan.x.rows() != nx || plan.x.cols() != K + 1 || plan.u.rows() != nu ||
      plan.t.size() != K + 1 || static_cast<int>(plan.slip.size()) != K || intervals != K)
    return "plan and problem sizes disagree";
  if (!frame.origin_W.allFinite() || !std::isfinite(frame.yaw_rad)) return "frame not finite";
  return nullptr;
}

// `out` sized for K intervals of `model`'s states and inputs, zero-filled.
void resizeTrajectory(int K, NmpcModel model, NmpcTrajectory& out) {
  const bool trbo = model == NmpcModel::Trbo1d;
  const int nx = trbo ? trbo1d::kNx : trb::kNx, nu = trbo ? trbo1d::kNu : trb::kNu;
  out.t.resize(static_cast<std::size_t>(K + 1));
  out.x.assign(static_cast<std::size_t>(K + 1), Eigen::VectorXd::Zero(nx));
  out.u.assign(static_cast<std::size_t>(K), Eigen::VectorXd::Zero(nu));
  out.modes.assign(static_cast<std::size_t>(K), StageMode{});
}
}  // namespace

std::string liftScootingPlan(const ScootingPlan& plan, const ScootingProblem& problem,
                             const SagittalFrame& frame, NmpcModel model, double t0_s,
                             NmpcTrajectory& out) {
  namespace sg = sagittal;
  if (const char* why = unliftable(plan, sg::kNx, sg::kNu, problem.numIntervals(), frame))
    return why;
  const int K = plan.numIntervals();
  if (static_cast<int>(plan.on_object.size()) != K) return "plan and problem sizes disagree";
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

  const int nq = trbo ? trbo1d::kNq : trb::kNq;
  resizeTrajectory(K, model, out);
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

std::string liftLateralSlidePlan(const LateralSlidePlan& plan, const LateralSlideProblem& problem,
                                 const SagittalFrame& frame, NmpcModel model, double t0_s,
                                 NmpcTrajectory& out) {
  namespace fr = frontal;
  if (const char* why = unliftable(plan, fr::kNx, fr::kNu, problem.numIntervals(), frame))
    return why;
  const int K = plan.numIntervals();
  if (static_cast<int>(plan.slip_direction.size()) != K) return "plan and problem sizes disagree";
  const bool trbo = model == NmpcModel::Trbo1d;
  const TrbParams& p = problem.params;
  const Eigen::Vector3d h = frame.heading(), l = frame.lateral(), ez = Eigen::Vector3d::UnitZ();
  if (trbo && (p.object_axis_W - l).norm() > 1e-9)
    return "the frame's lateral axis is not the object's slide axis";
  // Stance places along the heading relative to the torso COM, and the stance pitch.
  const Eigen::Matrix<double, trb::kNx, 1> stance = trbStandingState(p);
  double along_m[2];
  for (int i = 0; i < 2; ++i) along_m[i] = stance[trb::wheelPos(i)] - stance[trb::kTorsoPos];
  const int ow = problem.object_wheel == 0 ? 0 : 1;

  const int nq = trbo ? trbo1d::kNq : trb::kNq;
  resizeTrajectory(K, model, out);
  for (int k = 0; k <= K; ++k) {
    out.t[static_cast<std::size_t>(k)] = t0_s + plan.t[k];
    const auto xf = plan.x.col(k);
    Eigen::VectorXd& x = out.x[static_cast<std::size_t>(k)];
    x.segment<3>(trb::kTorsoPos) = frame.origin_W + xf[fr::kTorsoY] * l + xf[fr::kTorsoZ] * ez;
    x.segment<3>(trb::kTorsoEuler) =
        Eigen::Vector3d(xf[fr::kRoll], stance[trb::kTorsoEuler + 1], frame.yaw_rad);
    x.segment<3>(nq + trb::kTorsoPos) =
        xf[fr::kVel + fr::kTorsoY] * l + xf[fr::kVel + fr::kTorsoZ] * ez;
    x[nq + trb::kTorsoEuler] = xf[fr::kVel + fr::kRoll];
    for (int i = 0; i < 2; ++i) {
      x.segment<3>(trb::wheelPos(i)) =
          frame.origin_W + along_m[i] * h + xf[fr::wheelY(i)] * l + xf[fr::wheelZ(i)] * ez;
      x.segment<3>(nq + trb::wheelPos(i)) =
          xf[fr::kVel + fr::wheelY(i)] * l + xf[fr::kVel + fr::wheelZ(i)] * ez;
    }
    if (trbo) {
      x[trbo1d::kObjectPos] = p.object_axis_W.dot(frame.origin_W) + xf[fr::kObjectY];
      x[nq + trbo1d::kObjectPos] = xf[fr::kVel + fr::kObjectY];
    }
  }
  for (int k = 0; k < K; ++k) {
    const auto uf = plan.u.col(k);
    Eigen::VectorXd& u = out.u[static_cast<std::size_t>(k)];
    for (int i = 0; i < 2; ++i) {
      u.segment<3>(trb::legForce(i)) = uf[fr::legForce(i)] * l + uf[fr::legForce(i) + 1] * ez;
      u.segment<3>(trb::grf(i)) = uf[fr::grf(i)] * l + uf[fr::grf(i) + 1] * ez;
    }
    if (trbo) u[trbo1d::kObjectFriction] = uf[fr::kObjectFriction];
    StageMode& m = out.modes[static_cast<std::size_t>(k)];
    m.wheel[ow] = ContactMode::Object;
    m.wheel[1 - ow] = ContactMode::Ground;
    m.object =
        trbo && plan.slip[static_cast<std::size_t>(k)] ? ObjectMode::Slip : ObjectMode::Stick;
    m.slide_direction = plan.slip_direction[static_cast<std::size_t>(k)];
  }
  return "";
}

Eigen::Matrix<double, 16, 1> frontalStateOf(const Eigen::Ref<const Eigen::VectorXd>& x,
                                            const SagittalFrame& frame) {
  namespace fr = frontal;
  constexpr int nq = trbo1d::kNq;
  const Eigen::Vector3d l = frame.lateral();
  Eigen::Matrix<double, 16, 1> xf = Eigen::Matrix<double, 16, 1>::Zero();
  if (x.size() != trbo1d::kNx) return xf * NAN;
  const Eigen::Vector3d pt = x.segment<3>(trb::kTorsoPos) - frame.origin_W;
  const Eigen::Vector3d vt = x.segment<3>(nq + trb::kTorsoPos);
  xf[fr::kTorsoY] = l.dot(pt);
  xf[fr::kTorsoZ] = pt.z();
  xf[fr::kRoll] = x[trb::kTorsoEuler];
  xf[fr::kVel + fr::kTorsoY] = l.dot(vt);
  xf[fr::kVel + fr::kTorsoZ] = vt.z();
  xf[fr::kVel + fr::kRoll] = x[nq + trb::kTorsoEuler];
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d pw = x.segment<3>(trb::wheelPos(i)) - frame.origin_W;
    const Eigen::Vector3d vw = x.segment<3>(nq + trb::wheelPos(i));
    xf[fr::wheelY(i)] = l.dot(pw);
    xf[fr::wheelZ(i)] = pw.z();
    xf[fr::kVel + fr::wheelY(i)] = l.dot(vw);
    xf[fr::kVel + fr::wheelZ(i)] = vw.z();
  }
  xf[fr::kObjectY] = x[trbo1d::kObjectPos] - l.dot(frame.origin_W);
  xf[fr::kVel + fr::kObjectY] = x[nq + trbo1d::kObjectPos];
  return xf;
}

LateralSlidePlan planLateralSlideFrom(const Eigen::Ref<const Eigen::VectorXd>& x,
                                      LateralSlideProblem problem, double t0_s, NmpcTrajectory& out,
                                      const PlannerOptions& options) {
  LateralSlidePlan plan;
  if (x.size() != trbo1d::kNx || !x.allFinite()) {
    plan.status = PlannerStatus::InvalidInput;
    plan.message = "invalid input: the measured state is not a finite TRBO-1D state";
    return plan;
  }
  const Eigen::Vector3d& e_o = problem.params.object_axis_W;
  SagittalFrame frame;
  frame.yaw_rad = std::atan2(-e_o.x(), e_o.y());  // frame.lateral() = e_o
  frame.origin_W = x.segment<3>(trb::kTorsoPos);
  frame.origin_W.z() = 0.0;
  problem.x_init = frontalStateOf(x, frame);
  problem.x_init.tail<8>().setZero();
  plan = LateralSlidePlanner(options).plan(problem);
  if (plan.ok()) {
    const std::string why =
        liftLateralSlidePlan(plan, problem, frame, NmpcModel::Trbo1d, t0_s, out);
    if (!why.empty()) {
      plan.status = PlannerStatus::InvalidInput;
      plan.message = "invalid input: " + why;
    }
  }
  return plan;
}

}  // namespace pedi
