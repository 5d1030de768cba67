#include "pedi/control/trb_plan.hpp"

#include <algorithm>
#include <cmath>

#include "pedi/control/trb_state_mapping.hpp"
#include "pedi/model/trb_index.hpp"

namespace pedi {

void TrbPlan::resize(int N, int nx, int nu) {
  x.assign(static_cast<std::size_t>(N + 1), Eigen::VectorXd::Zero(nx));
  u.assign(static_cast<std::size_t>(N), Eigen::VectorXd::Zero(nu));
  modes.assign(static_cast<std::size_t>(N), StageMode{});
  valid = false;
}

void TrbPlan::assign(double t0, double dt, const NmpcSolution& sol, const ContactSchedule& s,
                     const Eigen::Vector3d& offset) {
  t0_s = t0;
  dt_s = dt;
  const int N = horizon();
  for (int k = 0; k <= N; ++k) x[k] = sol.x[k];
  for (int k = 0; k < N; ++k) {
    u[k] = sol.u[k];
    modes[k] = s[k];
  }
  torso_point_offset_W = offset;
  valid = true;
}

void wbcReferenceFromPlan(const TrbPlan& plan, double t, WbcReference& ref) {
  const int N = plan.horizon();
  const int nq = static_cast<int>(plan.x[0].size()) / 2;
  const double s = (t - plan.t0_s) / plan.dt_s;
  const bool past_end = s >= N;
  const int k = std::clamp(static_cast<int>(std::floor(s)), 0, N - 1);
  const double alpha = past_end ? 1.0 : std::clamp(s - k, 0.0, 1.0);
  const double tau = alpha * plan.dt_s;
  const Eigen::VectorXd& xa = plan.x[k];
  const Eigen::VectorXd& xb = plan.x[k + 1];
  const Eigen::VectorXd& u = plan.u[k];
  auto pos = [&](int i) -> Eigen::Vector3d {
    return (1.0 - alpha) * xa.segment<3>(i) + alpha * xb.segment<3>(i);
  };
  auto acc = [&](int i) -> Eigen::Vector3d {
    if (past_end) return Eigen::Vector3d::Zero();
    return (xb.segment<3>(nq + i) - xa.segment<3>(nq + i)) / plan.dt_s;
  };
  auto vel = [&](int i) -> Eigen::Vector3d {
    if (past_end) return xb.segment<3>(nq + i);
    return xa.segment<3>(nq + i) + tau * acc(i);
  };
  ref.torso_position = pos(trb::kTorsoPos) - plan.torso_point_offset_W;
  ref.torso_velocity = vel(trb::kTorsoPos);
  ref.torso_acceleration = acc(trb::kTorsoPos);
  const Eigen::Vector3d rpy = pos(trb::kTorsoEuler), rpy_dot = vel(trb::kTorsoEuler);
  ref.torso_rotation = rotationFromEulerZyx(rpy);
  ref.torso_angular_velocity = eulerRateToWorldOmega(rpy) * rpy_dot;
  if (past_end) {
    ref.torso_angular_acceleration.setZero();
  } else {
    const Eigen::Vector3d ea = xa.segment<3>(trb::kTorsoEuler),
                          eb = xb.segment<3>(trb::kTorsoEuler);
    const Eigen::Vector3d wa = eulerRateToWorldOmega(ea) * xa.segment<3>(nq + trb::kTorsoEuler);
    const Eigen::Vector3d wb = eulerRateToWorldOmega(eb) * xb.segment<3>(nq + trb::kTorsoEuler);
    ref.torso_angular_acceleration = (wb - wa) / plan.dt_s;
  }
  for (int i = 0; i < 2; ++i) {
    WbcWheelReference& w = ref.wheels[static_cast<std::size_t>(i)];
    w.position = pos(trb::wheelPos(i));
    w.velocity = vel(trb::wheelPos(i));
    w.acceleration = acc(trb::wheelPos(i));
    w.force = u.segment<3>(trb::grf(i));
    w.mode = plan.modes[k].wheel[static_cast<std::size_t>(i)];
    w.track_position = true;
    w.surface_velocity.setZero();
    w.surface_acceleration.setZero();
    if (nq == trbo1d::kNq && w.mode == ContactMode::Object) {
      const int so = nq + trbo1d::kObjectPos;
      const double a_o = past_end ? 0.0 : (xb[so] - xa[so]) / plan.dt_s;
      const double v_o = past_end ? xb[so] : xa[so] + tau * a_o;
      w.surface_velocity = v_o * plan.object_axis_W;
      w.surface_acceleration = a_o * plan.object_axis_W;
    }
  }
}

}  // namespace pedi
