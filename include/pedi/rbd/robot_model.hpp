#pragma once
// Full-order floating-base rigid-body model built from a URDF (Model/Data split, Pinocchio
// style). See docs/rbd.md for the conventions; the short version:
//
//   q = [p_B in W (3), quaternion W<-B (w, x, y, z) (4), joint positions (nj)]       nq = 7 + nj
//   v = [v_B: base-origin linear velocity in W (3), omega_B: base angular velocity in B (3),
//        joint velocities (nj)]                                                       nv = 6 + nj
//
// This is MuJoCo's free-joint convention (qpos/qvel of a free joint), so q and v map 1:1 onto
// MuJoCo's qpos/qvel when the joint order is the same. Frame Jacobians are world-aligned and
// stacked [linear; angular] (rows 0-2: velocity of the frame origin in W, rows 3-5: angular
// velocity in W). Gravity is -9.81 e_z unless changed.
//
// Only setup-time calls throw (the factories, name lookups frameId/jointId/link, the
// WheelContact constructor). The per-tick functions (algorithms.hpp) neither allocate nor
// throw; they take the integer ids that the lookups produce.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace pedi::rbd {

enum class JointType { kFreeFlyer, kRevolute, kContinuous, kPrismatic };

/// Rigid transform: x_parent = R * x_child + p.
struct Placement {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d act(const Eigen::Vector3d& x) const { return R * x + p; }
  Placement operator*(const Placement& o) const { return {R * o.R, R * o.p + p}; }
  Placement inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
};

/// Mass properties: mass, COM and rotational inertia about the COM, in one frame's coordinates.
struct Inertial {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about com, kg m^2
};

/// One moving body of the kinematic tree: a URDF link moved by a non-fixed joint (or the
/// floating root), with every link attached to it by fixed joints merged in.
struct Body {
  std::string name;        ///< the URDF link name
  std::string joint_name;  ///< URDF joint that moves it ("root_joint" for the free flyer)
  JointType type = JointType::kRevolute;
  int parent = -1;      ///< parent body index (-1 for the root)
  Placement placement;  ///< body frame at q_joint = 0, in the parent body frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit joint axis in the body frame
  int idx_q = 0, idx_v = 0, nq = 1, nv = 1;
  Inertial inertial;  ///< merged mass properties in the body frame
  int joint = -1;     ///< index into RobotModel::joints() (-1 for the root)
  // Fast paths (derived at construction): axis = axis_sign * e_{axis_index} when axis_index
  // >= 0; placement.R is the identity when placement_rotation_identity.
  int axis_index = -1;
  double axis_sign = 1.0;
  bool placement_rotation_identity = false;
};

/// An actuated one-dof joint with its URDF limits (continuous: +-inf position limits).
struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  int body = -1;  ///< the body it moves
  int idx_q = 0, idx_v = 0;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity_limit = std::numeric_limits<double>::infinity();  ///< 0 in URDF -> inf
  double effort_limit = std::numeric_limits<double>::infinity();    ///< 0 in URDF -> inf
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();                  ///< unit, in the body frame
};

/// A named frame rigidly attached to a body: every URDF link is one (a moving link's frame is
/// its body frame; a fixed-joint link keeps its own frame here after merging).
struct Frame {
  std::string name;
  int body = 0;
  Placement placement;  ///< in the body frame
  bool is_link = true;
};

/// Primitive collision shape of a URDF link (meshes are listed with kind kMesh, no size).
struct CollisionShape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh } kind = Kind::kBox;
  Eigen::Vector3d size =
      Eigen::Vector3d::Zero();  ///< box: full sizes; cylinder: (r, length, 0); sphere: (r, 0, 0)
  Placement origin;             ///< in the link frame
};

/// Original (unmerged) URDF link data, kept for reduced-model extraction and tooling.
struct LinkInfo {
  std::string name;
  std::string parent_joint;  ///< empty for the root
  int frame = -1;            ///< frame id of this link
  bool has_inertial = false;
  Inertial inertial;  ///< in the link frame (as in the URDF)
  std::vector<CollisionShape> collisions;
};

class RobotModel {
 public:
  /// Parse a URDF file / string; safe to call from several threads at once. Throws
  /// std::invalid_argument naming the link or joint, element and attribute at fault (unreadable
  /// or out-of-range number, missing or non-physical inertial on a moving link, unknown joint
  /// type, several roots or a link with two parents, zero joint axis, a root fixed to 'world',
  /// ...); a file that is not regular, or a document beyond urdf_limits.hpp, is refused before
  /// it is parsed (docs/robustness.md).
  static RobotModel fromUrdfFile(const std::string& path);
  static RobotModel fromUrdfString(const std::string& xml);

  const std::string& name() const { return name_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int numJoints() const { return static_cast<int>(joints_.size()); }
  int numBodies() const { return static_cast<int>(bodies_.size()); }

  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<Frame>& frames() const { return frames_; }
  const std::vector<LinkInfo>& links() const { return links_; }

  /// Throws std::invalid_argument("... unknown frame 'name' ...") if absent.
  int frameId(const std::string& frame_name) const;
  bool hasFrame(const std::string& frame_name) const;
  /// Index into joints() (q index = joints()[i].idx_q). Throws if absent.
  int jointId(const std::string& joint_name) const;
  /// URDF link record. Throws if absent.
  const LinkInfo& link(const std::string& link_name) const;

  /// Joint limits in joints() order (size numJoints()).
  Eigen::VectorXd lowerPositionLimits() const;
  Eigen::VectorXd upperPositionLimits() const;
  Eigen::VectorXd velocityLimits() const;
  Eigen::VectorXd effortLimits() const;

  /// Base at the origin, identity orientation, all joints 0.
  Eigen::VectorXd neutralConfiguration() const;
  double totalMass() const;

  /// Gravity vector in W (default (0, 0, -9.81)).
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);

  /// Integrates q by v over dt on the configuration manifold (the base orientation by the
  /// exponential map of omega_B dt, right-multiplied). q_out may alias q. No allocation.
  void integrate(const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                 Eigen::Ref<Eigen::VectorXd> q_out) const;

 private:
  friend class UrdfBuilder;
  std::string name_;
  int nq_ = 7, nv_ = 6;
  std::vector<Body> bodies_;
  std::vector<Joint> joints_;
  std::vector<Frame> frames_;
  std::vector<LinkInfo> links_;
  /// Per velocity index: the previous dof on the path to the root (-1 at the root).
  std::vector<int> dof_parent_;
  /// Per velocity index: the body it belongs to.
  std::vector<int> dof_body_;

 public:
  const std::vector<int>& dofParent() const { return dof_parent_; }
  const std::vector<int>& dofBody() const { return dof_body_; }
};

/// Spatial inertia in W about the world origin, in compact form: mass, first moment m c and
/// rotational inertia about the origin (I_c - m [c]x^2). Composite inertias are plain sums.
struct WorldInertia {
  double m = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
};

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Pre-sized workspace and results of the per-tick algorithms. Spatial quantities are in W,
/// about the world origin, stacked [linear; angular].
class RobotData {
 public:
  explicit RobotData(const RobotModel& model);

  Eigen::VectorXd q, v;                 ///< last inputs to forwardKinematics
  std::vector<Placement> oMb;           ///< body poses in W
  std::vector<Vector6d> vel;            ///< body spatial velocities (world origin, W axes)
  std::vector<Vector6d> acc_bias;       ///< body spatial accelerations at vdot = 0, no gravity
  std::vector<WorldInertia> inertia_O;  ///< body spatial inertias (W, world origin)
  std::vector<WorldInertia> Ycrb;       ///< composite rigid-body inertias (W, world origin)
  Matrix6Xd S;                          ///< motion subspace of every dof (W, world origin)
  Eigen::MatrixXd M;                    ///< mass matrix (full, symmetric; crba writes only the
                                        ///< non-zero pattern, so treat it as read-only)
  Eigen::VectorXd nle;                  ///< bias forces C(q,v) v + g(q)
  std::vector<Vector6d> force;          ///< RNEA workspace
  std::vector<Eigen::Vector3d> com_W;   ///< body COM in W
  bool kinematics_valid = false;
};

}  // namespace pedi::rbd
