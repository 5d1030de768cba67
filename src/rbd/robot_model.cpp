// RobotModel construction from URDF (urdfdom), RobotData sizing, configuration integration.
#include "pedi/rbd/robot_model.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pedi/rbd/urdf_limits.hpp"
#include "rbd/urdf_document_checks.hpp"
#include "rbd/urdfdom_parse.hpp"

namespace pedi::rbd {

namespace {

Placement fromUrdfPose(const urdf::Pose& pose) {
  Placement P;
  P.p = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  const auto& r = pose.rotation;
  P.R = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  return P;
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

// Mass, first moment and rotational inertia about the body origin, in body coordinates.
struct InertialAccumulator {
  double m = 0.0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_O = Eigen::Matrix3d::Zero();
  void add(const Inertial& in, const Placement& X) {  // `in` given in a frame placed at X
    const Eigen::Vector3d c = X.act(in.com);
    m += in.mass;
    mc += in.mass * c;
    I_O += X.R * in.inertia * X.R.transpose() +
           in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  Inertial result() const {
    Inertial out;
    out.mass = m;
    if (m <= 0.0) return out;
    out.com = mc / m;
    const Eigen::Vector3d& c = out.com;
    out.inertia = I_O - m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    out.inertia = 0.5 * (out.inertia + out.inertia.transpose());
    return out;
  }
};

// Empty string when physical; otherwise why not. strict: positive definite required.
std::string inertiaProblem(const Eigen::Matrix3d& I, bool strict) {
  if (!I.allFinite()) return "has non-finite entries";
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d l = es.eigenvalues();
  const double scale = std::max(l.cwiseAbs().maxCoeff(), 1e-300);
  const double tol = 1e-9 * scale;
  if (strict && l.minCoeff() <= 0.0)
    return "is not positive definite (eigenvalues " + fmt(l(0)) + ", " + fmt(l(1)) + ", " +
           fmt(l(2)) + ")";
  if (l.minCoeff() < -tol) return "has a negative eigenvalue (" + fmt(l.minCoeff()) + ")";
  if (l(0) + l(1) < l(2) - tol)
    return "violates the triangle inequality (principal moments " + fmt(l(0)) + ", " + fmt(l(1)) +
           ", " + fmt(l(2)) + ")";
  return {};
}

}  // namespace

class UrdfBuilder {
 public:
  RobotModel build(const std::string& xml) {
    detail::checkUrdfDocument(xml);
    const detail::UrdfdomParse parsed = detail::parseWithUrdfdom(xml);
    // urdfdom logs some errors (an unreadable <inertial>, say) and goes on with zeros: any
    // error it logs refuses the document.
    if (!parsed.model || !parsed.errors.empty())
      throw std::invalid_argument(
          "URDF: parse failed: " +
          (parsed.errors.empty() ? std::string("urdfdom rejected the document") : parsed.errors));
    const urdf::ModelInterface& urdf = *parsed.model;
    const urdf::LinkConstSharedPtr root = urdf.getRoot();
    if (!root) throw std::invalid_argument("URDF: no root link");
    if (root->name == "world") {
      const std::string by = root->child_joints.empty()
                                 ? std::string()
                                 : " (by joint '" + root->child_joints.front()->name + "')";
      throw std::invalid_argument(
          "URDF: the root link is 'world', so the robot is attached to the world" + by +
          "; RobotModel is floating-base only: remove the 'world' link and its joint (the model "
          "adds the free flyer itself)");
    }
    RobotModel model;
    model.name_ = urdf.getName();
    Body rootBody;
    rootBody.name = root->name;
    rootBody.joint_name = "root_joint";
    rootBody.type = JointType::kFreeFlyer;
    rootBody.parent = -1;
    rootBody.idx_q = 0;
    rootBody.idx_v = 0;
    rootBody.nq = 7;
    rootBody.nv = 6;
    model.bodies_.push_back(rootBody);
    accumulators_.assign(1, InertialAccumulator{});
    buildTree(model, *root);
    if (model.links_.size() != urdf.links_.size()) {
      std::string missing;
      for (const auto& entry : urdf.links_) {
        // C++17 lambdas cannot capture structured bindings (clang rejects it): name the key.
        const std::string& lname = entry.first;
        const bool seen = std::any_of(model.links_.begin(), model.links_.end(),
                                      [&](const LinkInfo& li) { return li.name == lname; });
        if (!seen) missing += (missing.empty() ? "'" : ", '") + lname + "'";
      }
      throw std::invalid_argument("URDF: links " + missing + " are not connected to the root '" +
                                  root->name + "' (kinematic loop?)");
    }

    // Finish bodies: merged inertials, checks, dof bookkeeping.
    int nq = 7, nv = 6;
    for (std::size_t b = 0; b < model.bodies_.size(); ++b) {
      Body& body = model.bodies_[b];
      body.inertial = accumulators_[b].result();
      if (!(body.inertial.mass > 0.0))
        throw std::invalid_argument("URDF: body '" + body.name +
                                    "' (with its fixed children) has no mass; a moving link "
                                    "needs an <inertial> with mass > 0");
      const std::string why = inertiaProblem(body.inertial.inertia, true);
      if (!why.empty())
        throw std::invalid_argument("URDF: merged inertia of body '" + body.name + "' " + why);
      body.placement_rotation_identity = body.placement.R == Eigen::Matrix3d::Identity();
      for (int k = 0; k < 3; ++k)
        if (std::abs(body.axis(k)) == 1.0 && body.axis((k + 1) % 3) == 0.0 &&
            body.axis((k + 2) % 3) == 0.0) {
          body.axis_index = k;
          body.axis_sign = body.axis(k);
        }
      if (b == 0) continue;
      body.idx_q = nq;
      body.idx_v = nv;
      ++nq;
      ++nv;
      Joint& j = model.joints_[body.joint];
      j.idx_q = body.idx_q;
      j.idx_v = body.idx_v;
    }
    model.nq_ = nq;
    model.nv_ = nv;
    model.dof_parent_.assign(nv, -1);
    model.dof_body_.assign(nv, 0);
    for (int k = 1; k < 6; ++k) model.dof_parent_[k] = k - 1;
    for (std::size_t b = 1; b < model.bodies_.size(); ++b) {
      const Body& body = model.bodies_[b];
      const Body& parent = model.bodies_[body.parent];
      model.dof_parent_[body.idx_v] = parent.idx_v + parent.nv - 1;
      model.dof_body_[body.idx_v] = static_cast<int>(b);
    }
    return model;
  }

 private:
  std::vector<InertialAccumulator> accumulators_;

  // A joint still to be added: its parent link sits on `body` at placement X_parent.
  struct PendingJoint {
    const urdf::Joint* joint;
    const urdf::Link* parent_link;
    int body;
    Placement X_parent;
  };

  // Depth-first from the root with an explicit stack (a recursion would overflow on long
  // chains), children in joint-name order: deterministic, and for Tron1 the SDK joint order.
  void buildTree(RobotModel& model, const urdf::Link& root) {
    std::vector<PendingJoint> stack;
    addLink(model, root, 0, Placement{}, true, "", stack);
    while (!stack.empty()) {
      const PendingJoint pending = stack.back();
      stack.pop_back();
      addJoint(model, pending, stack);
    }
  }

  // Adds `link` to body `body` at placement X (link frame in body frame) and queues its child
  // joints. `moving`: the link is the body's own link (moved by a joint, or the root), not a
  // fixed-joint child.
  void addLink(RobotModel& model, const urdf::Link& link, int body, const Placement& X, bool moving,
               const std::string& parent_joint, std::vector<PendingJoint>& stack) {
    LinkInfo info;
    info.name = link.name;
    info.parent_joint = parent_joint;
    Frame frame;
    frame.name = link.name;
    frame.body = body;
    frame.placement = X;
    frame.is_link = true;
    info.frame = static_cast<int>(model.frames_.size());
    model.frames_.push_back(frame);

    const std::string who = "link '" + link.name + "'" +
                            (parent_joint.empty() ? std::string(" (root)")
                                                  : " (child of joint '" + parent_joint + "')");
    if (link.inertial) {
      const urdf::Inertial& in = *link.inertial;
      const Placement O = fromUrdfPose(in.origin);
      Eigen::Matrix3d I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      if (!std::isfinite(in.mass) || in.mass < 0.0 || in.mass > urdf_limits::kMaxMass_kg)
        throw std::invalid_argument("URDF: <inertial><mass> of " + who + " has invalid value " +
                                    fmt(in.mass));
      if (moving && parent_joint.size() && in.mass <= 0.0)
        throw std::invalid_argument("URDF: " + who +
                                    " is moved by a joint but its <inertial><mass> value is 0");
      if (!O.p.allFinite() || !O.R.allFinite())
        throw std::invalid_argument("URDF: <inertial><origin> of " + who + " is not finite");
      const std::string why = inertiaProblem(I, moving && !parent_joint.empty());
      if (!why.empty())
        throw std::invalid_argument("URDF: <inertial><inertia> of " + who + " " + why);
      info.has_inertial = true;
      info.inertial.mass = in.mass;
      info.inertial.com = O.p;
      info.inertial.inertia = O.R * I * O.R.transpose();  // about the COM, link axes
      accumulators_[body].add(info.inertial, X);
    } else if (moving && !parent_joint.empty()) {
      throw std::invalid_argument("URDF: " + who +
                                  " is moved by a joint but has no <inertial> element");
    }
    for (const auto& c : link.collision_array) {
      if (!c || !c->geometry) continue;
      CollisionShape shape;
      shape.origin = fromUrdfPose(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& g = static_cast<const urdf::Box&>(*c->geometry);
          shape.kind = CollisionShape::Kind::kBox;
          shape.size = Eigen::Vector3d(g.dim.x, g.dim.y, g.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& g = static_cast<const urdf::Cylinder&>(*c->geometry);
          shape.kind = CollisionShape::Kind::kCylinder;
          shape.size = Eigen::Vector3d(g.radius, g.length, 0.0);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& g = static_cast<const urdf::Sphere&>(*c->geometry);
          shape.kind = CollisionShape::Kind::kSphere;
          shape.size = Eigen::Vector3d(g.radius, 0.0, 0.0);
          break;
        }
        default:
          shape.kind = CollisionShape::Kind::kMesh;
      }
      if (!shape.size.allFinite() || !shape.origin.p.allFinite() || !shape.origin.R.allFinite())
        throw std::invalid_argument("URDF: <collision> of " + who + " is not finite");
      info.collisions.push_back(shape);
    }
    model.links_.push_back(info);

    std::vector<const urdf::Joint*> children;
    children.reserve(link.child_joints.size());
    for (const auto& jp : link.child_joints) children.push_back(jp.get());
    // Pushed in reverse name order, so that they are popped in name order.
    std::sort(children.begin(), children.end(),
              [](const urdf::Joint* a, const urdf::Joint* b) { return a->name > b->name; });
    for (const urdf::Joint* j : children) stack.push_back({j, &link, body, X});
  }

  void addJoint(RobotModel& model, const PendingJoint& pending, std::vector<PendingJoint>& stack) {
    const urdf::Joint& uj = *pending.joint;
    const std::string jwho = "joint '" + uj.name + "'";
    const urdf::Link* child = nullptr;
    for (const auto& cl : pending.parent_link->child_links)
      if (cl && cl->name == uj.child_link_name) child = cl.get();
    if (!child)
      throw std::invalid_argument("URDF: " + jwho + " names unknown child link '" +
                                  uj.child_link_name + "'");
    const Placement Oj = fromUrdfPose(uj.parent_to_joint_origin_transform);
    if (!Oj.p.allFinite() || !Oj.R.allFinite() ||
        Oj.p.cwiseAbs().maxCoeff() > urdf_limits::kMaxLength_m)
      throw std::invalid_argument("URDF: <origin> attribute 'xyz' of " + jwho +
                                  " is not finite or over " + fmt(urdf_limits::kMaxLength_m) +
                                  " m");
    const Placement Xj = pending.X_parent * Oj;
    if (uj.mimic)
      throw std::invalid_argument("URDF: " + jwho + " uses <mimic>, which is not supported");
    if (uj.type == urdf::Joint::FIXED) {
      addLink(model, *child, pending.body, Xj, false, uj.name, stack);
      return;
    }
    Body nb;
    nb.name = child->name;
    nb.joint_name = uj.name;
    nb.parent = pending.body;
    nb.placement = Xj;
    switch (uj.type) {
      case urdf::Joint::REVOLUTE:
        nb.type = JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        nb.type = JointType::kContinuous;
        break;
      case urdf::Joint::PRISMATIC:
        nb.type = JointType::kPrismatic;
        break;
      case urdf::Joint::FLOATING:
        throw std::invalid_argument("URDF: " + jwho +
                                    " has type 'floating'; only the root may float (the "
                                    "model adds the free flyer itself)");
      case urdf::Joint::PLANAR:
        throw std::invalid_argument("URDF: " + jwho + " has unsupported type 'planar'");
      default:
        throw std::invalid_argument("URDF: " + jwho + " has an unknown joint type");
    }
    const Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
    const double axis_norm = axis.stableNorm();
    if (!std::isfinite(axis_norm) || axis_norm < 1e-12)
      throw std::invalid_argument("URDF: <axis> attribute 'xyz' of " + jwho +
                                  " is zero or not finite");
    nb.axis = axis / axis_norm;
    Joint j;
    j.name = uj.name;
    j.type = nb.type;
    j.axis = nb.axis;
    if (uj.limits) {
      const auto& L = *uj.limits;
      if (nb.type != JointType::kContinuous) {
        if (!(L.lower <= L.upper))
          throw std::invalid_argument("URDF: <limit> of " + jwho + " has lower " + fmt(L.lower) +
                                      " > upper " + fmt(L.upper));
        j.lower = L.lower;
        j.upper = L.upper;
      }
      if (!(L.velocity >= 0.0) || !(L.effort >= 0.0) || !std::isfinite(L.velocity) ||
          !std::isfinite(L.effort))
        throw std::invalid_argument("URDF: <limit> of " + jwho +
                                    " has a negative or non-finite velocity or effort");
      if (L.velocity > 0.0) j.velocity_limit = L.velocity;
      if (L.effort > 0.0) j.effort_limit = L.effort;
    }
    const int nbi = static_cast<int>(model.bodies_.size());
    j.body = nbi;
    nb.joint = static_cast<int>(model.joints_.size());
    model.joints_.push_back(j);
    model.bodies_.push_back(nb);
    accumulators_.emplace_back();
    addLink(model, *child, nbi, Placement{}, true, uj.name, stack);
  }
};

RobotModel RobotModel::fromUrdfString(const std::string& xml) {
  UrdfBuilder b;
  return b.build(xml);
}

RobotModel RobotModel::fromUrdfFile(const std::string& path) {
  const std::string text = detail::readUrdfFile(path);
  try {
    return fromUrdfString(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + " (file '" + path + "')");
  }
}

int RobotModel::frameId(const std::string& frame_name) const {
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (frames_[i].name == frame_name) return static_cast<int>(i);
  throw std::invalid_argument("RobotModel '" + name_ + "': unknown frame '" + frame_name + "'");
}

bool RobotModel::hasFrame(const std::string& frame_name) const {
  return std::any_of(frames_.begin(), frames_.end(),
                     [&](const Frame& f) { return f.name == frame_name; });
}

int RobotModel::jointId(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == joint_name) return static_cast<int>(i);
  throw std::invalid_argument("RobotModel '" + name_ + "': unknown joint '" + joint_name + "'");
}

const LinkInfo& RobotModel::link(const std::string& link_name) const {
  for (const auto& l : links_)
    if (l.name == link_name) return l;
  throw std::invalid_argument("RobotModel '" + name_ + "': unknown link '" + link_name + "'");
}

namespace {
template <class F>
Eigen::VectorXd collect(const std::vector<Joint>& joints, F f) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t i = 0; i < joints.size(); ++i) out(static_cast<Eigen::Index>(i)) = f(joints[i]);
  return out;
}
}  // namespace

Eigen::VectorXd RobotModel::lowerPositionLimits() const {
  return collect(joints_, [](const Joint& j) { return j.lower; });
}
Eigen::VectorXd RobotModel::upperPositionLimits() const {
  return collect(joints_, [](const Joint& j) { return j.upper; });
}
Eigen::VectorXd RobotModel::velocityLimits() const {
  return collect(joints_, [](const Joint& j) { return j.velocity_limit; });
}
Eigen::VectorXd RobotModel::effortLimits() const {
  return collect(joints_, [](const Joint& j) { return j.effort_limit; });
}

Eigen::VectorXd RobotModel::neutralConfiguration() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq_);
  q(3) = 1.0;
  return q;
}

double RobotModel::totalMass() const {
  double m = 0.0;
  for (const auto& b : bodies_) m += b.inertial.mass;
  return m;
}

void RobotModel::integrate(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                           Eigen::Ref<Eigen::VectorXd> q_out) const {
  const Eigen::Quaterniond quat(q(3), q(4), q(5), q(6));
  const Eigen::Vector3d w = v.segment<3>(3) * dt;
  const double angle = w.norm();
  Eigen::Quaterniond dq = Eigen::Quaterniond::Identity();
  if (angle > 0.0) dq = Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
  const Eigen::Quaterniond qn = (quat * dq).normalized();
  const Eigen::Vector3d p = q.head<3>() + v.head<3>() * dt;
  const int nj = nq_ - 7;
  q_out.segment(7, nj) = q.segment(7, nj) + v.segment(6, nj) * dt;
  q_out.head<3>() = p;
  q_out(3) = qn.w();
  q_out(4) = qn.x();
  q_out(5) = qn.y();
  q_out(6) = qn.z();
}

RobotData::RobotData(const RobotModel& model)
    : q(model.neutralConfiguration()),
      v(Eigen::VectorXd::Zero(model.nv())),
      oMb(model.bodies().size()),
      vel(model.bodies().size(), Vector6d::Zero()),
      acc_bias(model.bodies().size(), Vector6d::Zero()),
      inertia_O(model.bodies().size()),
      Ycrb(model.bodies().size()),
      S(Matrix6Xd::Zero(6, model.nv())),
      M(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      nle(Eigen::VectorXd::Zero(model.nv())),
      force(model.bodies().size(), Vector6d::Zero()),
      com_W(model.bodies().size(), Eigen::Vector3d::Zero()) {}

}  // namespace pedi::rbd
