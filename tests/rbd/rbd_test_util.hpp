#pragma once
// Helpers shared by the rbd tests: random configurations and a random URDF tree writer.

#include <Eigen/Geometry>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "pedi/rbd/robot_model.hpp"

namespace pedi::rbd::test {

inline std::string tron1UrdfPath() {
  return std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf";
}

inline std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

/// Random unit quaternion (w, x, y, z) in q(3..6), random base position, random joint angles
/// within [-2, 2] (prismatic within [-0.3, 0.3]); random velocities of size scale.
inline void randomState(const RobotModel& model, std::mt19937& rng, Eigen::VectorXd& q,
                        Eigen::VectorXd& v, double vscale = 2.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q.resize(model.nq());
  v.resize(model.nv());
  for (int i = 0; i < 3; ++i) q(i) = u(rng);
  Eigen::Vector4d quat(u(rng), u(rng), u(rng), u(rng));
  quat.normalize();
  q.segment<4>(3) = quat;
  for (const auto& j : model.joints())
    q(j.idx_q) = (j.type == JointType::kPrismatic ? 0.3 : 2.0) * u(rng);
  for (int i = 0; i < model.nv(); ++i) v(i) = vscale * u(rng);
}

struct RandomTreeOptions {
  int num_links = 12;
  int max_depth = 6;
  bool allow_fixed = true;
  bool allow_prismatic = true;
  bool chain = false;  ///< each link's parent is the previous link (depth = num_links - 1)
  /// Write each inertia diagonal in a rotated inertial frame (random rpy) instead of as a full
  /// tensor; the same set of physical inertias, in the form MuJoCo compiles without its
  /// limited-precision eigendecomposition.
  bool diagonal_in_rotated_frame = false;
};

/// Writes a random URDF tree: random masses, inertias (physical: principal moments from
/// a, b, c > 0 as (b+c, a+c, a+b)), inertial offsets and rpy, joint origins, rpy, axes (not
/// normalised) and types (revolute, continuous, prismatic, fixed).
inline std::string randomUrdf(std::mt19937& rng, const RandomTreeOptions& opt = {}) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.05, 1.0);
  std::vector<int> depth(1, 0);
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<robot name=\"random_tree\">\n";
  auto inertial = [&](double mass) {
    const double a = 0.01 + 0.3 * pos(rng), b = 0.01 + 0.3 * pos(rng), c = 0.01 + 0.3 * pos(rng);
    const Eigen::Vector3d d(b + c, a + c, a + b);
    Eigen::Quaterniond r(u(rng), u(rng), u(rng), u(rng));
    r.normalize();
    const Eigen::Matrix3d R = r.toRotationMatrix();
    const Eigen::Matrix3d I = opt.diagonal_in_rotated_frame
                                  ? Eigen::Matrix3d(mass * d.asDiagonal())
                                  : Eigen::Matrix3d(mass * R * d.asDiagonal() * R.transpose());
    std::ostringstream s;
    s << "    <inertial>\n      <origin xyz=\"" << num(0.3 * u(rng)) << " " << num(0.3 * u(rng))
      << " " << num(0.3 * u(rng)) << "\" rpy=\"" << num(3.0 * u(rng)) << " " << num(1.5 * u(rng))
      << " " << num(3.0 * u(rng)) << "\"/>\n      <mass value=\"" << num(mass)
      << "\"/>\n      <inertia ixx=\"" << num(I(0, 0)) << "\" ixy=\"" << num(I(0, 1)) << "\" ixz=\""
      << num(I(0, 2)) << "\" iyy=\"" << num(I(1, 1)) << "\" iyz=\"" << num(I(1, 2)) << "\" izz=\""
      << num(I(2, 2)) << "\"/>\n    </inertial>\n";
    return s.str();
  };
  os << "  <link name=\"link0\">\n" << inertial(0.5 + 5.0 * pos(rng)) << "  </link>\n";
  for (int i = 1; i < opt.num_links; ++i) {
    int parent;
    do {
      parent = opt.chain ? i - 1 : std::uniform_int_distribution<int>(0, i - 1)(rng);
    } while (!opt.chain && depth[parent] >= opt.max_depth);
    depth.push_back(depth[parent] + 1);
    const double t = 0.5 * (u(rng) + 1.0);
    std::string type = t < 0.35  ? "revolute"
                       : t < 0.6 ? "continuous"
                       : t < 0.8 ? "prismatic"
                                 : "fixed";
    if (type == "prismatic" && !opt.allow_prismatic) type = "revolute";
    if (type == "fixed" && !opt.allow_fixed) type = "continuous";
    os << "  <link name=\"link" << i << "\">\n" << inertial(0.1 + 3.0 * pos(rng)) << "  </link>\n";
    os << "  <joint name=\"joint" << i << "\" type=\"" << type << "\">\n    <origin xyz=\""
       << num(0.5 * u(rng)) << " " << num(0.5 * u(rng)) << " " << num(0.5 * u(rng)) << "\" rpy=\""
       << num(3.0 * u(rng)) << " " << num(1.5 * u(rng)) << " " << num(3.0 * u(rng))
       << "\"/>\n    <parent link=\"link" << parent << "\"/>\n    <child link=\"link" << i
       << "\"/>\n";
    if (type != "fixed") {
      Eigen::Vector3d ax(u(rng), u(rng), u(rng));
      if (ax.norm() < 0.1) ax = Eigen::Vector3d(0.3, 0.2, 1.0);
      ax.normalize();  // MuJoCo and the model both normalise; keep the written axis unit
      os << "    <axis xyz=\"" << num(ax.x()) << " " << num(ax.y()) << " " << num(ax.z())
         << "\"/>\n";
    }
    if (type == "revolute")
      os << "    <limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"5\"/>\n";
    if (type == "prismatic")
      os << "    <limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"5\"/>\n";
    os << "  </joint>\n";
  }
  os << "</robot>\n";
  return os.str();
}

}  // namespace pedi::rbd::test
