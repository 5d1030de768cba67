#include "pedi/model/trb_model.hpp"

#include <cmath>

namespace pedi {

Eigen::Matrix<double, trb::kNx, 1> trbStandingState(const TrbParams& p, double yaw_rad,
                                                    const Eigen::Vector2d& xy_world) {
  using namespace trb;
  Eigen::Matrix<double, kNx, 1> x = Eigen::Matrix<double, kNx, 1>::Zero();
  // Balanced: pitch the torso (legs fixed in the torso frame) until the torso COM is above the
  // mean wheel centre, so that vertical leg forces produce no pitch moment.
  const Eigen::Vector3d w = 0.5 * (p.wheel_centre_stance_B[0] + p.wheel_centre_stance_B[1]);
  const double pitch = std::atan2(w.x(), -w.z());
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  const double torso_height = p.wheel_radius_m - (R * w).z();
  x.segment<3>(kTorsoPos) = Eigen::Vector3d(xy_world.x(), xy_world.y(), torso_height);
  x(kTorsoEuler + 1) = pitch;
  x(kTorsoEuler + 2) = yaw_rad;
  for (int i = 0; i < 2; ++i)
    x.segment<3>(wheelPos(i)) = x.segment<3>(kTorsoPos) + R * p.wheel_centre_stance_B[i];
  return x;
}

}  // namespace pedi
