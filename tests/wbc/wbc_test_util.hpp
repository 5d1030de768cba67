#pragma once
// Shared set-up of the WBC tests: the Tron1 model, random states and consistent references.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/wbc/wbc.hpp"

namespace pedi::test {

inline std::string tron1UrdfPath() {
  return std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf";
}

/// Random state near standing: joints within half their range around 0 (clamped to the limits),
/// base tilted by up to `tilt` rad, velocities up to `vel` (rad/s, m/s).
inline WbcState randomState(const rbd::RobotModel& model, std::mt19937& rng, double tilt = 0.2,
                            double vel = 1.0) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  WbcState s;
  s.q = model.neutralConfiguration();
  s.v = Eigen::VectorXd::Zero(model.nv());
  s.q.head<3>() << 0.1 * U(rng), 0.1 * U(rng), 0.9068 + 0.02 * U(rng);
  const Eigen::Vector3d axis(U(rng), U(rng), U(rng));
  const Eigen::Quaterniond quat(Eigen::AngleAxisd(tilt * U(rng), axis.normalized()) *
                                Eigen::AngleAxisd(3.0 * U(rng), Eigen::Vector3d::UnitZ()));
  s.q[3] = quat.w();
  s.q[4] = quat.x();
  s.q[5] = quat.y();
  s.q[6] = quat.z();
  for (const rbd::Joint& j : model.joints()) {
    const double lo = std::isfinite(j.lower) ? j.lower : -3.0;
    const double hi = std::isfinite(j.upper) ? j.upper : 3.0;
    s.q[j.idx_q] = std::clamp(0.4 * U(rng) * std::min(hi - lo, 2.0), lo, hi);
  }
  for (int i = 0; i < model.nv(); ++i) s.v[i] = vel * U(rng);
  return s;
}

/// A reference near the current state: torso and wheel targets offset by up to `offset`,
/// desired forces sharing the weight, ground contact for both wheels.
inline WbcReference referenceNear(const rbd::RobotModel& model, const WbcConfig& cfg,
                                  const WbcState& s, std::mt19937& rng, double offset = 0.02) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  rbd::RobotData data(model);
  rbd::update(model, data, s.q, s.v);
  const int base = model.frameId(cfg.base_frame);
  const rbd::Placement X = rbd::framePlacement(model, data, base);
  WbcReference r;
  r.torso_position =
      X.act(cfg.torso_point_in_base) + offset * Eigen::Vector3d(U(rng), U(rng), U(rng));
  r.torso_velocity = 0.1 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  r.torso_acceleration = 0.5 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  r.torso_rotation = (Eigen::AngleAxisd(5 * offset * U(rng),
                                        Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized()) *
                      Eigen::Quaterniond(X.R))
                         .toRotationMatrix();
  r.torso_angular_velocity = 0.1 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  r.torso_angular_acceleration = 0.5 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  const double weight = model.totalMass() * 9.81;
  for (int i = 0; i < 2; ++i) {
    rbd::WheelContact wc(model, cfg.wheel_frames[static_cast<std::size_t>(i)], cfg.wheel_radius_m);
    wc.compute(model, data, Eigen::Vector3d::UnitZ());
    WbcWheelReference& w = r.wheels[static_cast<std::size_t>(i)];
    w.mode = ContactMode::Ground;
    w.position = wc.centre_W + offset * Eigen::Vector3d(U(rng), U(rng), U(rng));
    w.velocity = 0.1 * Eigen::Vector3d(U(rng), U(rng), U(rng));
    w.force = Eigen::Vector3d(5 * U(rng), 5 * U(rng), 0.5 * weight);
  }
  return r;
}

}  // namespace pedi::test
