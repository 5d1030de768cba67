// Per-tick rigid-body algorithms. Everything is expressed in the world frame about the world
// origin (spatial vectors [linear; angular]), which makes the motion subspaces, CRBA and the
// Jacobians transform-free; see docs/rbd.md.
#include "pedi/rbd/algorithms.hpp"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace pedi::rbd {

namespace {

inline Vector6d motionCross(const Vector6d& a, const Vector6d& b) {
  // [v; w] x [v2; w2] = [w x v2 + v x w2; w x w2]
  Vector6d out;
  const Eigen::Vector3d v = a.head<3>(), w = a.tail<3>();
  out.head<3>() = w.cross(b.head<3>()) + v.cross(b.tail<3>());
  out.tail<3>() = w.cross(b.tail<3>());
  return out;
}

inline Vector6d forceCross(const Vector6d& a, const Vector6d& f) {
  // [v; w] x* [f; n] = [w x f; v x f + w x n]
  Vector6d out;
  const Eigen::Vector3d v = a.head<3>(), w = a.tail<3>();
  out.head<3>() = w.cross(f.head<3>());
  out.tail<3>() = v.cross(f.head<3>()) + w.cross(f.tail<3>());
  return out;
}

// Spatial inertia in compact world form times a motion [v; w]:
// [m v - h x w; h x v + I w].
inline Vector6d inertiaTimes(const WorldInertia& Y, const Vector6d& mv) {
  Vector6d out;
  const Eigen::Vector3d v = mv.head<3>(), w = mv.tail<3>();
  out.head<3>() = Y.m * v - Y.h.cross(w);
  out.tail<3>() = Y.h.cross(v) + Y.I * w;
  return out;
}

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

inline Eigen::Matrix3d axisRotation(const Eigen::Vector3d& a, double angle) {
  // Rodrigues; a is unit.
  const double s = std::sin(angle), c = std::cos(angle);
  const Eigen::Matrix3d K = skew(a);
  return Eigen::Matrix3d::Identity() + s * K + (1.0 - c) * (K * K);
}

}  // namespace

void forwardKinematics(const RobotModel& model, RobotData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  assert(q.size() == model.nq() && v.size() == model.nv());
  data.q = q;
  data.v = v;
  const auto& bodies = model.bodies();
  // Root: free flyer.
  {
    Placement& X = data.oMb[0];
    X.p = q.head<3>();
    X.R = Eigen::Quaterniond(q(3), q(4), q(5), q(6)).normalized().toRotationMatrix();
    const Eigen::Vector3d pdot = v.head<3>();
    const Eigen::Vector3d w = X.R * v.segment<3>(3);
    data.S.block<3, 3>(0, 0).setIdentity();
    data.S.block<3, 3>(3, 0).setZero();
    data.S.block<3, 3>(0, 3) = skew(X.p) * X.R;  // v_O = p x w
    data.S.block<3, 3>(3, 3) = X.R;
    Vector6d& V = data.vel[0];
    V.head<3>() = pdot + X.p.cross(w);
    V.tail<3>() = w;
    Vector6d& A = data.acc_bias[0];
    A.head<3>() = pdot.cross(w);
    A.tail<3>().setZero();
  }
  const int nb = static_cast<int>(bodies.size());
  for (int i = 1; i < nb; ++i) {
    const Body& b = bodies[i];
    const Placement& P = data.oMb[b.parent];
    const double qi = q(b.idx_q);
    const double vi = v(b.idx_v);
    Placement& X = data.oMb[i];
    const Eigen::Matrix3d Rp =
        b.placement_rotation_identity ? P.R : Eigen::Matrix3d(P.R * b.placement.R);
    const Eigen::Vector3d pj = P.act(b.placement.p);
    Vector6d Si;
    if (b.type == JointType::kPrismatic) {
      X.R = Rp;
      const Eigen::Vector3d a = Rp * b.axis;
      X.p = pj + a * qi;
      Si.head<3>() = a;
      Si.tail<3>().setZero();
    } else {
      Eigen::Vector3d a;
      if (b.axis_index >= 0) {
        // Rotation about a signed basis axis: two columns mix, one is kept.
        const int k = b.axis_index, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        const double th = b.axis_sign * qi;
        const double c = std::cos(th), sn = std::sin(th);
        a = b.axis_sign * Rp.col(k);
        X.R.col(k) = Rp.col(k);
        X.R.col(k1) = c * Rp.col(k1) + sn * Rp.col(k2);
        X.R.col(k2) = c * Rp.col(k2) - sn * Rp.col(k1);
      } else {
        X.R = Rp * axisRotation(b.axis, qi);
        a = Rp * b.axis;  // = X.R * axis
      }
      X.p = pj;
      Si.head<3>() = X.p.cross(a);
      Si.tail<3>() = a;
    }
    data.S.col(b.idx_v) = Si;
    const Vector6d Vj = Si * vi;
    data.vel[i] = data.vel[b.parent] + Vj;
    data.acc_bias[i] = data.acc_bias[b.parent] + motionCross(data.vel[i], Vj);
  }
  for (int i = 0; i < nb; ++i) {
    const Placement& X = data.oMb[i];
    const Inertial& in = bodies[i].inertial;
    const Eigen::Vector3d c = X.act(in.com);
    data.com_W[i] = c;
    WorldInertia& Y = data.inertia_O[i];
    Y.m = in.mass;
    Y.h = in.mass * c;
    // Parallel-axis theorem: I_O = R I_c R^T + m (|c|^2 1 - c c^T).
    Y.I.noalias() = X.R * in.inertia * X.R.transpose();
    Y.I.noalias() -= in.mass * c * c.transpose();
    Y.I.diagonal().array() += in.mass * c.squaredNorm();
  }
  data.kinematics_valid = true;
}

void crba(const RobotModel& model, RobotData& data) {
  const auto& bodies = model.bodies();
  const int nb = static_cast<int>(bodies.size());
  for (int i = 0; i < nb; ++i) data.Ycrb[i] = data.inertia_O[i];
  for (int i = nb - 1; i > 0; --i) {
    WorldInertia& P = data.Ycrb[bodies[i].parent];
    const WorldInertia& C = data.Ycrb[i];
    P.m += C.m;
    P.h += C.h;
    P.I += C.I;
  }
  const auto& dof_parent = model.dofParent();
  const auto& dof_body = model.dofBody();
  const int nv = model.nv();
  const Placement& Xb = data.oMb[0];
  // Joint dofs: M_jk = S_j^T (Y_k^c S_k) along the ancestor chain; the free-flyer rows in
  // closed form: linear rows = the force F_lin itself, angular rows = R^T (F_ang + F_lin x p)
  // (the force moved to the base origin, in base axes).
  for (int k = nv - 1; k >= 6; --k) {
    const Vector6d F = inertiaTimes(data.Ycrb[dof_body[k]], data.S.col(k));
    int j = k;
    for (; j >= 6; j = dof_parent[j]) {
      const double mjk = data.S.col(j).dot(F);
      data.M(j, k) = mjk;
      data.M(k, j) = mjk;
    }
    Eigen::Matrix<double, 6, 1> col;
    col.head<3>() = F.head<3>();
    col.tail<3>().noalias() = Xb.R.transpose() * (F.tail<3>() + F.head<3>().cross(Xb.p));
    data.M.block<6, 1>(0, k) = col;
    data.M.block<1, 6>(k, 0) = col.transpose();
  }
  // Free-flyer block from the total composite inertia (m, h = m c, I about the world origin):
  // [[m 1, -[h - m p]x R], [R^T [h - m p]x, R^T I_p R]], I_p = inertia about the base origin.
  {
    const WorldInertia& Y = data.Ycrb[0];
    const Eigen::Vector3d hr = Y.h - Y.m * Xb.p;  // first moment about the base origin
    // I_p = I_O + [h]x [p]x + [p]x [h]x - m [p]x^2  (reference point moved from O to p)
    const Eigen::Matrix3d Pp = skew(Xb.p), Hh = skew(Y.h);
    const Eigen::Matrix3d Ip = Y.I + Hh * Pp + Pp * Hh - Y.m * Pp * Pp;
    const Eigen::Matrix3d Bl = -skew(hr) * Xb.R;
    data.M.block<3, 3>(0, 0) = Y.m * Eigen::Matrix3d::Identity();
    data.M.block<3, 3>(0, 3) = Bl;
    data.M.block<3, 3>(3, 0) = Bl.transpose();
    const Eigen::Matrix3d Ib = Xb.R.transpose() * Ip * Xb.R;
    data.M.block<3, 3>(3, 3) = 0.5 * (Ib + Ib.transpose());  // exactly symmetric
  }
  // Entries between dofs on different branches stay at the zero they were sized with.
}

void nonLinearEffects(const RobotModel& model, RobotData& data) {
  const auto& bodies = model.bodies();
  const int nb = static_cast<int>(bodies.size());
  Vector6d ag;  // gravity as a fictitious upward acceleration of the world
  ag.head<3>() = -model.gravity;
  ag.tail<3>().setZero();
  for (int i = 0; i < nb; ++i) {
    const WorldInertia& Y = data.inertia_O[i];
    const Vector6d& V = data.vel[i];
    data.force[i] = inertiaTimes(Y, data.acc_bias[i] + ag) + forceCross(V, inertiaTimes(Y, V));
  }
  for (int i = nb - 1; i > 0; --i) data.force[bodies[i].parent] += data.force[i];
  const Placement& Xb = data.oMb[0];
  const Vector6d& f0 = data.force[0];
  data.nle.head<3>() = f0.head<3>();
  data.nle.segment<3>(3).noalias() = Xb.R.transpose() * (f0.tail<3>() + f0.head<3>().cross(Xb.p));
  for (int i = 1; i < nb; ++i)
    data.nle(bodies[i].idx_v) = data.S.col(bodies[i].idx_v).dot(data.force[i]);
}

void update(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
            const Eigen::Ref<const Eigen::VectorXd>& v) {
  forwardKinematics(model, data, q, v);
  crba(model, data);
  nonLinearEffects(model, data);
}

Eigen::Vector3d centerOfMass(const RobotModel& model, const RobotData& data) {
  double m = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  const int nb = model.numBodies();
  for (int i = 0; i < nb; ++i) {
    m += data.inertia_O[i].m;
    h += data.inertia_O[i].h;
  }
  return h / m;
}

Placement framePlacement(const RobotModel& model, const RobotData& data, int frame) {
  const Frame& f = model.frames()[frame];
  return data.oMb[f.body] * f.placement;
}

Vector6d frameVelocity(const RobotModel& model, const RobotData& data, int frame) {
  const Frame& f = model.frames()[frame];
  const Eigen::Vector3d x = data.oMb[f.body].act(f.placement.p);
  const Vector6d& V = data.vel[f.body];
  Vector6d out;
  out.head<3>() = V.head<3>() + V.tail<3>().cross(x);
  out.tail<3>() = V.tail<3>();
  return out;
}

namespace {
template <class Derived>
void bodyJacobianAt(const RobotModel& model, const RobotData& data, int body,
                    const Eigen::Vector3d& x, Eigen::MatrixBase<Derived>& J, bool angular,
                    bool zero = true) {
  // Only the columns of the body's ancestor dofs are non-zero; `zero` = false leaves the other
  // columns as they are (callers that sized J with zeros once).
  if (zero) J.setZero();
  const Body& b = model.bodies()[body];
  const auto& dof_parent = model.dofParent();
  for (int k = b.idx_v + b.nv - 1; k >= 0; k = dof_parent[k]) {
    const auto s = data.S.col(k);
    J.col(k).template head<3>() = s.template head<3>() + s.template tail<3>().cross(x);
    if (angular) J.col(k).template tail<3>() = s.template tail<3>();
  }
}
}  // namespace

void frameJacobian(const RobotModel& model, const RobotData& data, int frame,
                   Eigen::Ref<Eigen::MatrixXd> J) {
  assert(J.rows() == 6 && J.cols() == model.nv());
  const Frame& f = model.frames()[frame];
  const Eigen::Vector3d x = data.oMb[f.body].act(f.placement.p);
  bodyJacobianAt(model, data, f.body, x, J, true);
}

void pointJacobian(const RobotModel& model, const RobotData& data, int body,
                   const Eigen::Vector3d& point_W, Eigen::Ref<Eigen::MatrixXd> J) {
  assert(J.rows() == 3 && J.cols() == model.nv());
  bodyJacobianAt(model, data, body, point_W, J, false);
}

Eigen::Vector3d pointClassicalAcceleration(const RobotModel&, const RobotData& data, int body,
                                           const Eigen::Vector3d& x) {
  // Classical acceleration of a body-fixed point from the spatial one:
  // a_x = a_O + wdot x x + w x v_x.
  const Vector6d& A = data.acc_bias[body];
  const Vector6d& V = data.vel[body];
  const Eigen::Vector3d w = V.tail<3>();
  const Eigen::Vector3d vx = V.head<3>() + w.cross(x);
  return A.head<3>() + A.tail<3>().cross(x) + w.cross(vx);
}

Vector6d frameClassicalAcceleration(const RobotModel& model, const RobotData& data, int frame) {
  const Frame& f = model.frames()[frame];
  const Eigen::Vector3d x = data.oMb[f.body].act(f.placement.p);
  Vector6d out;
  out.head<3>() = pointClassicalAcceleration(model, data, f.body, x);
  out.tail<3>() = data.acc_bias[f.body].tail<3>();
  return out;
}

WheelContact::WheelContact(const RobotModel& model, const std::string& wheel_frame, double r)
    : frame(model.frameId(wheel_frame)), radius(r) {
  if (!(r > 0.0) || !std::isfinite(r))
    throw std::invalid_argument("WheelContact: radius of '" + wheel_frame + "' must be > 0");
  const Frame& f = model.frames()[frame];
  body = f.body;
  const Body& b = model.bodies()[body];
  if (b.type != JointType::kRevolute && b.type != JointType::kContinuous)
    throw std::invalid_argument("WheelContact: frame '" + wheel_frame + "' is on body '" + b.name +
                                "', which is not moved by a revolute/continuous joint");
  axis_body = b.axis;
  J_centre = Matrix3Xd::Zero(3, model.nv());
  J_point = Matrix3Xd::Zero(3, model.nv());
}

void WheelContact::compute(const RobotModel& model, const RobotData& data,
                           const Eigen::Vector3d& n) {
  const Frame& f = model.frames()[frame];
  const Placement& X = data.oMb[body];
  centre_W = X.act(f.placement.p);
  axis_W = X.R * axis_body;
  const Eigen::Vector3d& a = axis_W;
  // z = component of n perpendicular to a, normalised ( = x x y with x = a x n / |a x n| ).
  const double an = a.dot(n);
  const Eigen::Vector3d u = n - an * a;
  const double un = u.norm();
  degenerate = !(un > 1e-9);
  Eigen::Vector3d z;
  if (degenerate) {
    // Axis parallel to the normal: pick any direction perpendicular to a.
    const Eigen::Vector3d t =
        std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    z = (t - t.dot(a) * a).normalized();
  } else {
    z = u / un;
  }
  const Eigen::Vector3d x = a.cross(z);  // = (a x n)/|a x n|
  R_contact.col(0) = x;
  R_contact.col(1) = a;
  R_contact.col(2) = z;
  point_W = centre_W - radius * z;

  bodyJacobianAt(model, data, body, centre_W, J_centre, false, false);
  bodyJacobianAt(model, data, body, point_W, J_point, false, false);
  jdotv_centre = pointClassicalAcceleration(model, data, body, centre_W);

  // d/dt (v_c) with v_c = v_w - r w x z:  a_w - r wdot x z - r w x zdot  (at vdot = 0).
  const Vector6d& V = data.vel[body];
  const Eigen::Vector3d w = V.tail<3>();
  const Eigen::Vector3d wdot = data.acc_bias[body].tail<3>();
  Eigen::Vector3d zdot = Eigen::Vector3d::Zero();
  if (!degenerate) {
    const Eigen::Vector3d adot = w.cross(a);
    const Eigen::Vector3d udot = -(adot.dot(n)) * a - an * adot;
    zdot = (udot - z * z.dot(udot)) / un;
  }
  jdotv_point = jdotv_centre - radius * wdot.cross(z) - radius * w.cross(zdot);
}

}  // namespace pedi::rbd
