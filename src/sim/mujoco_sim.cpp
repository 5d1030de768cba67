#include "pedi/sim/mujoco_sim.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pedi/control/trb_state_mapping.hpp"
#include "pedi/rbd/algorithms.hpp"

namespace pedi::sim {

std::string sceneFile(const std::string& name) {
  return std::string(PEDI_MODELS_DIR) + "/tron1/" + name;
}

Eigen::VectorXd standingConfiguration(const rbd::RobotModel& robot, const std::string& wheel_frame,
                                      double wheel_radius_m, double clearance_m) {
  return crouchedConfiguration(robot, 0.0, 0.0, wheel_frame, wheel_radius_m, clearance_m);
}

Eigen::VectorXd crouchedConfiguration(const rbd::RobotModel& robot, double hip_rad, double knee_rad,
                                      const std::string& wheel_frame, double wheel_radius_m,
                                      double clearance_m) {
  Eigen::VectorXd q = robot.neutralConfiguration();
  for (const rbd::Joint& j : robot.joints()) {
    const double side = j.name.find("_R_") != std::string::npos ? -1.0 : 1.0;
    if (j.name.rfind("hip", 0) == 0) q[j.idx_q] = hip_rad * side;
    if (j.name.rfind("knee", 0) == 0) q[j.idx_q] = knee_rad * side;
  }
  rbd::RobotData data(robot);
  rbd::forwardKinematics(robot, data, q, Eigen::VectorXd::Zero(robot.nv()));
  const double wheel_z = rbd::framePlacement(robot, data, robot.frameId(wheel_frame)).p.z();
  q[2] = -wheel_z + wheel_radius_m + clearance_m;
  return q;
}

TorsoMotion torsoMotion(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  TorsoMotion m;
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  m.position_W = q.head<3>();
  m.rpy = eulerZyxFromRotation(R);
  m.velocity_W = v.head<3>();
  m.omega_W = R * v.segment<3>(3);
  m.forward_speed_mps =
      m.velocity_W.dot(Eigen::Vector3d(std::cos(m.rpy.z()), std::sin(m.rpy.z()), 0.0));
  return m;
}

JointCommand JointCommand::zero(int n) {
  JointCommand c;
  c.tau_ff = Eigen::VectorXd::Zero(n);
  c.q_des = Eigen::VectorXd::Zero(n);
  c.dq_des = Eigen::VectorXd::Zero(n);
  c.kp = Eigen::VectorXd::Zero(n);
  c.kd = Eigen::VectorXd::Zero(n);
  return c;
}

SensorNoise SensorNoise::tron1() {
  SensorNoise n;
  n.orientation_std_rad = std::sqrt(0.0012);
  n.gyro_std_radps = std::sqrt(0.0004);
  n.accelerometer_std_mps2 = std::sqrt(0.01);
  n.joint_position_std_rad = 1e-3;
  n.joint_velocity_std_radps = 1e-2;
  return n;
}

SensorNoise SensorNoise::tron1WithImuBias() {
  SensorNoise n = tron1();
  n.gyro_bias_radps = Eigen::Vector3d(0.01, -0.008, 0.006);
  n.accelerometer_bias_mps2 = Eigen::Vector3d(0.15, -0.1, 0.12);
  n.gyro_bias_walk_radps_per_sqrt_s = 1e-3;
  n.accelerometer_bias_walk_mps2_per_sqrt_s = 3e-3;
  return n;
}

MujocoSim::MujocoSim(const std::string& scene_xml, const rbd::RobotModel& robot,
                     const MujocoSimConfig& config)
    : cfg_(config), rng_(config.seed) {
  if (!(cfg_.physics_dt_s > 0.0) || !std::isfinite(cfg_.physics_dt_s))
    throw std::invalid_argument("MujocoSim: physics_dt_s must be positive and finite");
  char err[1000] = "";
  m_ = mj_loadXML(scene_xml.c_str(), nullptr, err, sizeof(err));
  if (!m_) throw std::runtime_error("MujocoSim: cannot load '" + scene_xml + "': " + err);
  m_->opt.timestep = cfg_.physics_dt_s;
  d_ = mj_makeData(m_);
  const int nj = robot.numJoints();
  tau_max_.resize(nj);
  for (const rbd::Joint& j : robot.joints()) {
    const int id = mj_name2id(m_, mjOBJ_JOINT, j.name.c_str());
    if (id < 0) throw std::invalid_argument("MujocoSim: the scene has no joint '" + j.name + "'");
    int a = -1;
    for (int k = 0; k < m_->nu; ++k)
      if (m_->actuator_trntype[k] == mjTRN_JOINT && m_->actuator_trnid[2 * k] == id) a = k;
    if (a < 0) throw std::invalid_argument("MujocoSim: no motor drives joint '" + j.name + "'");
    qadr_.push_back(m_->jnt_qposadr[id]);
    vadr_.push_back(m_->jnt_dofadr[id]);
    act_.push_back(a);
    tau_max_[static_cast<int>(act_.size()) - 1] =
        m_->actuator_ctrllimited[a] ? std::max(std::abs(m_->actuator_ctrlrange[2 * a]),
                                               std::abs(m_->actuator_ctrlrange[2 * a + 1]))
                                    : j.effort_limit;
  }
  if (m_->nq < 7 || m_->jnt_type[0] != mjJNT_FREE)
    throw std::invalid_argument("MujocoSim: the robot's free joint must come first in the scene");
  torso_body_ = mj_name2id(m_, mjOBJ_BODY, cfg_.torso_body.c_str());
  imu_site_ = mj_name2id(m_, mjOBJ_SITE, cfg_.imu_site.c_str());
  if (torso_body_ < 0)
    throw std::invalid_argument("MujocoSim: no torso body '" + cfg_.torso_body + "'");
  auto sensor = [&](const char* name) {
    const int id = mj_name2id(m_, mjOBJ_SENSOR, name);
    return id < 0 ? -1 : m_->sensor_adr[id];
  };
  sensor_quat_ = sensor("quat");
  sensor_gyro_ = sensor("gyro");
  sensor_acc_ = sensor("acc");
  if (sensor_quat_ < 0 || sensor_gyro_ < 0 || sensor_acc_ < 0)
    throw std::invalid_argument("MujocoSim: the scene needs sensors 'quat', 'gyro' and 'acc'");
  cmd_ = JointCommand::zero(nj);
  gyro_bias_ = cfg_.noise.gyro_bias_radps;
  acc_bias_ = cfg_.noise.accelerometer_bias_mps2;
  reading_.q.resize(nj);
  reading_.dq.resize(nj);
  reading_.tau = Eigen::VectorXd::Zero(nj);
  mj_forward(m_, d_);
}

MujocoSim::~MujocoSim() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void MujocoSim::reset(const Eigen::VectorXd& q) {
  reset(q, Eigen::VectorXd::Zero(6 + numJoints()));
}

void MujocoSim::reset(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  const int nj = numJoints();
  if (q.size() != 7 + nj || v.size() != 6 + nj)
    throw std::invalid_argument("MujocoSim::reset: q or v has the wrong size");
  // Keep the other free bodies' poses (objects placed by the scene or setBodyPosition).
  std::vector<double> qpos(d_->qpos, d_->qpos + m_->nq);
  mj_resetData(m_, d_);
  std::copy(qpos.begin(), qpos.end(), d_->qpos);
  for (int i = 0; i < 7; ++i) d_->qpos[i] = q[i];
  for (int i = 0; i < 6; ++i) d_->qvel[i] = v[i];
  for (int j = 0; j < nj; ++j) {
    d_->qpos[qadr_[j]] = q[7 + j];
    d_->qvel[vadr_[j]] = v[6 + j];
  }
  cmd_ = JointCommand::zero(nj);
  push_until_ = -1.0;
  rng_.seed(cfg_.seed);
  gauss_.reset();
  gyro_bias_ = cfg_.noise.gyro_bias_radps;
  acc_bias_ = cfg_.noise.accelerometer_bias_mps2;
  bias_time_s_ = 0.0;
  mj_forward(m_, d_);
}

void MujocoSim::setCommand(const JointCommand& c) {
  const int nj = numJoints();
  auto fits = [nj](const Eigen::VectorXd& x) { return x.size() == nj; };
  auto fitsOrEmpty = [nj](const Eigen::VectorXd& x) { return x.size() == nj || x.size() == 0; };
  if (!fits(c.tau_ff) || !fitsOrEmpty(c.q_des) || !fitsOrEmpty(c.dq_des) || !fitsOrEmpty(c.kp) ||
      !fitsOrEmpty(c.kd))
    throw std::invalid_argument("MujocoSim::setCommand: vector sizes differ from the joints");
  cmd_.tau_ff = c.tau_ff;
  auto copyOrZero = [](const Eigen::VectorXd& from, Eigen::VectorXd& to) {
    if (from.size() == 0)
      to.setZero();
    else
      to = from;
  };
  copyOrZero(c.q_des, cmd_.q_des);
  copyOrZero(c.dq_des, cmd_.dq_des);
  copyOrZero(c.kp, cmd_.kp);
  copyOrZero(c.kd, cmd_.kd);
}

void MujocoSim::step() {
  for (int j = 0; j < numJoints(); ++j) {
    const double q = d_->qpos[qadr_[j]], dq = d_->qvel[vadr_[j]];
    double tau =
        cmd_.kp[j] * (cmd_.q_des[j] - q) + cmd_.kd[j] * (cmd_.dq_des[j] - dq) + cmd_.tau_ff[j];
    if (!std::isfinite(tau)) tau = 0.0;  // a NaN command must not poison the physics
    tau = std::clamp(tau, -tau_max_[j], tau_max_[j]);
    d_->ctrl[act_[j]] = tau;
    reading_.tau[j] = tau;
  }
  double* f = d_->xfrc_applied + 6 * torso_body_;
  if (d_->time < push_until_) {
    for (int i = 0; i < 3; ++i) f[i] = push_force_[i];
  } else {
    for (int i = 0; i < 3; ++i) f[i] = 0.0;
  }
  mj_step(m_, d_);
}

void MujocoSim::applyTorsoImpulse(const Eigen::Vector3d& impulse_Ns, double duration_s) {
  if (!(duration_s > 0.0) || !impulse_Ns.allFinite())
    throw std::invalid_argument("MujocoSim::applyTorsoImpulse: bad impulse or duration");
  push_force_ = impulse_Ns / duration_s;
  push_until_ = d_->time + duration_s - 0.5 * cfg_.physics_dt_s;
}

double MujocoSim::time() const { return d_->time; }

void MujocoSim::trueState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const {
  for (int i = 0; i < 7; ++i) q[i] = d_->qpos[i];
  for (int i = 0; i < 6; ++i) v[i] = d_->qvel[i];
  for (int j = 0; j < numJoints(); ++j) {
    q[7 + j] = d_->qpos[qadr_[j]];
    v[6 + j] = d_->qvel[vadr_[j]];
  }
}

const SensorReading& MujocoSim::sense() {
  const SensorNoise& n = cfg_.noise;
  auto noise = [this](double std) { return std > 0.0 ? std * gauss_(rng_) : 0.0; };
  reading_.time_s = d_->time;
  if (d_->time > bias_time_s_) {
    const double sq = std::sqrt(d_->time - bias_time_s_);
    for (int i = 0; i < 3; ++i) {
      gyro_bias_[i] += noise(n.gyro_bias_walk_radps_per_sqrt_s * sq);
      acc_bias_[i] += noise(n.accelerometer_bias_walk_mps2_per_sqrt_s * sq);
    }
    bias_time_s_ = d_->time;
  }
  for (int j = 0; j < numJoints(); ++j) {
    reading_.q[j] = d_->qpos[qadr_[j]] + noise(n.joint_position_std_rad);
    reading_.dq[j] = d_->qvel[vadr_[j]] + noise(n.joint_velocity_std_radps);
  }
  const double* s = d_->sensordata;
  Eigen::Quaterniond quat(s[sensor_quat_], s[sensor_quat_ + 1], s[sensor_quat_ + 2],
                          s[sensor_quat_ + 3]);
  if (n.orientation_std_rad > 0.0) {
    const Eigen::Vector3d e(noise(n.orientation_std_rad), noise(n.orientation_std_rad),
                            noise(n.orientation_std_rad));
    if (e.norm() > 0.0)
      quat = quat * Eigen::Quaterniond(Eigen::AngleAxisd(e.norm(), e.normalized()));
  }
  reading_.imu.quat_wxyz = Eigen::Vector4d(quat.w(), quat.x(), quat.y(), quat.z());
  for (int i = 0; i < 3; ++i) {
    reading_.imu.gyro_radps[i] = s[sensor_gyro_ + i] + gyro_bias_[i] + noise(n.gyro_std_radps);
    reading_.imu.acc_mps2[i] = s[sensor_acc_ + i] + acc_bias_[i] + noise(n.accelerometer_std_mps2);
  }
  return reading_;
}

namespace {
int freeJointOf(const mjModel* m, const std::string& body) {
  const int b = mj_name2id(m, mjOBJ_BODY, body.c_str());
  if (b < 0) throw std::invalid_argument("MujocoSim: no body '" + body + "'");
  const int j = m->body_jntadr[b];
  if (j < 0 || m->jnt_type[j] != mjJNT_FREE)
    throw std::invalid_argument("MujocoSim: body '" + body + "' has no free joint");
  return j;
}
}  // namespace

BodyState MujocoSim::bodyState(const std::string& body) const {
  const int j = freeJointOf(m_, body);
  const double* q = d_->qpos + m_->jnt_qposadr[j];
  const double* v = d_->qvel + m_->jnt_dofadr[j];
  BodyState s;
  s.position_W = Eigen::Vector3d(q[0], q[1], q[2]);
  s.quat_wxyz = Eigen::Vector4d(q[3], q[4], q[5], q[6]);
  s.velocity_W = Eigen::Vector3d(v[0], v[1], v[2]);
  return s;
}

void MujocoSim::setBodyPosition(const std::string& body, const Eigen::Vector3d& p) {
  const int j = freeJointOf(m_, body);
  double* q = d_->qpos + m_->jnt_qposadr[j];
  double* v = d_->qvel + m_->jnt_dofadr[j];
  for (int i = 0; i < 3; ++i) q[i] = p[i];
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
  for (int i = 0; i < 6; ++i) v[i] = 0.0;
  mj_forward(m_, d_);
}

double MujocoSim::normalContactForce(const std::string& geom) const {
  const int g = mj_name2id(m_, mjOBJ_GEOM, geom.c_str());
  if (g < 0) throw std::invalid_argument("MujocoSim: no geom '" + geom + "'");
  double total = 0.0;
  mjtNum f[6];
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    if (c.geom1 != g && c.geom2 != g) continue;
    mj_contactForce(m_, d_, i, f);
    total += f[0];
  }
  return total;
}

Eigen::Vector3d MujocoSim::contactForce(const std::string& on, const std::string& from) const {
  const int a = mj_name2id(m_, mjOBJ_GEOM, on.c_str()),
            b = mj_name2id(m_, mjOBJ_GEOM, from.c_str());
  if (a < 0 || b < 0)
    throw std::invalid_argument("MujocoSim: no geom '" + (a < 0 ? on : from) + "'");
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  mjtNum f[6];
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const bool ab = c.geom1 == a && c.geom2 == b, ba = c.geom1 == b && c.geom2 == a;
    if (!ab && !ba) continue;
    mj_contactForce(m_, d_, i, f);
    // f is in the contact frame (rows of c.frame: normal from geom1 to geom2, then the two
    // tangents) and acts on geom2; geom1 gets the opposite.
    Eigen::Vector3d fw = Eigen::Vector3d::Zero();
    for (int r = 0; r < 3; ++r)
      fw += f[r] * Eigen::Vector3d(c.frame[3 * r], c.frame[3 * r + 1], c.frame[3 * r + 2]);
    total += ba ? fw : -fw;
  }
  return total;
}

}  // namespace pedi::sim

namespace pedi::sim {
void MujocoSim::setGeomPosition(const std::string& geom, const Eigen::Vector3d& p) {
  const int id = mj_name2id(m_, mjOBJ_GEOM, geom.c_str());
  if (id < 0) throw std::invalid_argument("MujocoSim: no geom '" + geom + "'");
  for (int i = 0; i < 3; ++i) m_->geom_pos[3 * id + i] = p[i];
  mj_forward(m_, d_);
}

Eigen::Vector3d MujocoSim::sitePosition(const std::string& site) const {
  const int id = mj_name2id(m_, mjOBJ_SITE, site.c_str());
  if (id < 0) throw std::invalid_argument("MujocoSim: no site '" + site + "'");
  return Eigen::Vector3d(d_->site_xpos[3 * id], d_->site_xpos[3 * id + 1],
                         d_->site_xpos[3 * id + 2]);
}
}  // namespace pedi::sim
