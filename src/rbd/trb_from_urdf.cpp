// TrbParams from a full-order model (the lumping rule of the model layer, on URDF links).
#include <cmath>
#include <stdexcept>

#include "pedi/model/trb_params.hpp"
#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"

namespace pedi::rbd {

namespace {

struct ZeroPose {
  const RobotModel& robot;
  RobotData data;
  Placement base_inv;
  ZeroPose(const RobotModel& r, const std::string& base) : robot(r), data(r) {
    const Eigen::VectorXd q = r.neutralConfiguration();
    forwardKinematics(r, data, q, Eigen::VectorXd::Zero(r.nv()));
    base_inv = framePlacement(r, data, r.frameId(base)).inverse();
  }
  Placement linkInBase(const std::string& link) const {
    return base_inv * framePlacement(robot, data, robot.frameId(link));
  }
  BodyInertial body(const std::string& link) const {
    const LinkInfo& info = robot.link(link);
    if (!info.has_inertial)
      throw std::invalid_argument("trbParamsFromUrdf: link '" + link + "' has no <inertial>");
    const Placement X = linkInBase(link);
    BodyInertial b;
    b.name = link;
    b.mass_kg = info.inertial.mass;
    b.com_base = X.act(info.inertial.com);
    b.inertia_com_base = X.R * info.inertial.inertia * X.R.transpose();
    return b;
  }
};

}  // namespace

TrbLumpingInput trbLumpingInput(const RobotModel& robot, const TrbLinkNames& names) {
  const ZeroPose zp(robot, names.base);
  TrbLumpingInput in;
  for (const auto& l : names.torso) in.torso_bodies.push_back(zp.body(l));
  for (int i = 0; i < 2; ++i) {
    for (const auto& l : names.wheel_bodies[i]) in.wheel_bodies[i].push_back(zp.body(l));
    in.wheel_centre_base[i] = zp.linkInBase(names.wheel[i]).p;
    in.abad_point_base[i] = zp.linkInBase(names.abad[i]).p;
    in.wheel_lateral_offset_m[i] = in.wheel_centre_base[i].y() - in.abad_point_base[i].y();
  }
  // Spin inertia of the (left) wheel link about its joint axis through the joint origin.
  const LinkInfo& wl = robot.link(names.wheel[0]);
  if (wl.parent_joint.empty())
    throw std::invalid_argument("trbParamsFromUrdf: wheel link '" + wl.name + "' has no joint");
  const Joint& j = robot.joints()[robot.jointId(wl.parent_joint)];
  const Eigen::Vector3d& a = j.axis;  // in the wheel link frame (= its joint frame)
  const Inertial& w = robot.link(names.wheel[0]).inertial;
  const Eigen::Vector3d& c = w.com;
  const Eigen::Matrix3d Io =
      w.inertia + w.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  in.wheel_spin_inertia_kgm2 = a.dot(Io * a);
  if (names.wheel_radius_m > 0.0) {
    in.wheel_radius_m = names.wheel_radius_m;
  } else {
    for (const auto& s : wl.collisions) {
      if (s.kind == CollisionShape::Kind::kCylinder) {
        in.wheel_radius_m = s.size.x();
        break;
      }
    }
    if (!(in.wheel_radius_m > 0.0))
      throw std::invalid_argument("trbParamsFromUrdf: wheel link '" + wl.name +
                                  "' has no cylinder <collision>; pass the wheel radius");
  }
  return in;
}

TrbParams trbParamsFromUrdf(const RobotModel& robot, const TrbLinkNames& names) {
  return TrbParams::fromLumping(trbLumpingInput(robot, names));
}

}  // namespace pedi::rbd
