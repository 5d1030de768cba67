// Cross-check of the rigid-body model against MuJoCo 2.2.2 loading the same URDF: forward
// kinematics, mass matrix (mj_fullM), bias forces (qfrc_bias) and Jacobians (mj_jac,
// mj_jacBody) at random configurations and velocities, on Tron1 and on random URDF trees.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "rbd/rbd_test_util.hpp"

namespace pedi::rbd {
namespace {

using test::num;

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct MjDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDeleter>;

std::string attr(const std::string& xml, std::size_t from, std::size_t to, const std::string& tag,
                 const std::string& name, const std::string& fallback) {
  const std::size_t t = xml.find("<" + tag + " ", from);
  if (t == std::string::npos || t >= to) return fallback;
  const std::size_t end = xml.find('>', t);
  const std::size_t a = xml.find(" " + name + "=\"", t);
  if (a == std::string::npos || a > end) return fallback;
  const std::size_t v0 = a + name.size() + 3;
  return xml.substr(v0, xml.find('"', v0) - v0);
}

Eigen::Vector3d vec3(const std::string& s) {
  std::istringstream is(s);
  Eigen::Vector3d v;
  is >> v.x() >> v.y() >> v.z();
  return v;
}

// URDF rpy (fixed X, Y, Z) <-> rotation matrix.
Eigen::Matrix3d rpyToMatrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// MuJoCo compiles a full inertia tensor through a limited-precision eigendecomposition
// (~1e-8 relative, checked on its body_inertia/body_iquat), which alone would break a 1e-9
// comparison. So the copy given to MuJoCo states each inertia in its principal frame (diagonal,
// rotation folded into the inertial origin's rpy), computed here to double precision. The
// physics is the same; the model under test still parses the original text.
std::string principalAxesCopy(const std::string& urdf) {
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t a = urdf.find("<inertial>", pos);
    if (a == std::string::npos) break;
    const std::size_t b = urdf.find("</inertial>", a);
    const std::string xyz = attr(urdf, a, b, "origin", "xyz", "0 0 0");
    const Eigen::Vector3d rpy = vec3(attr(urdf, a, b, "origin", "rpy", "0 0 0"));
    const std::string mass = attr(urdf, a, b, "mass", "value", "0");
    auto I = [&](const char* n) { return std::stod(attr(urdf, a, b, "inertia", n, "0")); };
    Eigen::Matrix3d In;
    In << I("ixx"), I("ixy"), I("ixz"), I("ixy"), I("iyy"), I("iyz"), I("ixz"), I("iyz"), I("izz");
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(In);
    Eigen::Matrix3d V = es.eigenvectors();
    if (V.determinant() < 0) V.col(0) = -V.col(0);
    const Eigen::Matrix3d R = rpyToMatrix(rpy) * V;
    const Eigen::Vector3d ypr = R.eulerAngles(2, 1, 0);
    const Eigen::Vector3d d = es.eigenvalues();
    out += urdf.substr(pos, a - pos);
    out += "<inertial><origin xyz=\"" + xyz + "\" rpy=\"" + num(ypr(2)) + " " + num(ypr(1)) + " " +
           num(ypr(0)) + "\"/><mass value=\"" + mass + "\"/><inertia ixx=\"" + num(d(0)) +
           "\" ixy=\"0\" ixz=\"0\" iyy=\"" + num(d(1)) + "\" iyz=\"0\" izz=\"" + num(d(2)) +
           "\"/></inertial>";
    pos = b + std::string("</inertial>").size();
  }
  out += urdf.substr(pos);
  return out;
}

// MuJoCo's URDF import fixes the root link to the world. A dummy root link named "world"
// (which MuJoCo maps onto its world body) with a `floating` joint to the real root gives the
// free joint; fixed-joint links stay bodies (fusestatic="false"); inertias as given.
MjModelPtr loadUrdfInMujoco(const std::string& urdf_in, const std::string& root_link,
                            const std::string& tag) {
  std::string xml = principalAxesCopy(urdf_in);
  const auto pos = xml.find('>', xml.find("<robot"));
  const std::string extra =
      "\n  <mujoco><compiler discardvisual=\"true\" fusestatic=\"false\" balanceinertia=\"false\" "
      "inertiafromgeom=\"false\"/></mujoco>\n"
      "  <link name=\"world\"/>\n"
      "  <joint name=\"pedi_float\" type=\"floating\"><parent link=\"world\"/>"
      "<child link=\"" +
      root_link + "\"/></joint>\n";
  xml.insert(pos + 1, extra);
  const std::string path = ::testing::TempDir() + "/pedi_rbd_" + tag + ".urdf";
  {
    std::ofstream f(path);
    f << std::setprecision(17) << xml;
  }
  char err[1024] = {0};
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  std::remove(path.c_str());
  EXPECT_NE(m, nullptr) << "MuJoCo could not load the URDF: " << err;
  return MjModelPtr(m);
}

// Maps the model's velocity index -> MuJoCo dof index and q index -> qpos index.
struct IndexMap {
  std::vector<int> v, q;
};

IndexMap mapIndices(const RobotModel& model, const mjModel* m) {
  IndexMap map;
  map.v.assign(model.nv(), -1);
  map.q.assign(model.nq(), -1);
  const int free = mj_name2id(m, mjOBJ_JOINT, "pedi_float");
  EXPECT_GE(free, 0);
  EXPECT_EQ(m->jnt_type[free], mjJNT_FREE);
  for (int k = 0; k < 6; ++k) map.v[k] = m->jnt_dofadr[free] + k;
  for (int k = 0; k < 7; ++k) map.q[k] = m->jnt_qposadr[free] + k;
  for (const auto& j : model.joints()) {
    const int id = mj_name2id(m, mjOBJ_JOINT, j.name.c_str());
    EXPECT_GE(id, 0) << j.name;
    map.v[j.idx_v] = m->jnt_dofadr[id];
    map.q[j.idx_q] = m->jnt_qposadr[id];
  }
  EXPECT_EQ(m->nv, model.nv());
  EXPECT_EQ(m->nq, model.nq());
  return map;
}

double maxAbs(const Eigen::MatrixXd& A) { return A.size() ? A.cwiseAbs().maxCoeff() : 0.0; }

// Compares everything at `trials` random states. Returns the number of comparisons made.
void compareWithMujoco(const RobotModel& model, const mjModel* m, int trials, std::mt19937& rng,
                       double tol) {
  MjDataPtr d(mj_makeData(m));
  RobotData data(model);
  const IndexMap map = mapIndices(model, m);
  const int nv = model.nv();
  Eigen::VectorXd q, v;
  Eigen::MatrixXd Mmj(nv, nv), J(6, nv), Jp(3, nv);
  std::vector<mjtNum> fullM(nv * nv), jacp(3 * nv), jacr(3 * nv);
  for (int t = 0; t < trials; ++t) {
    test::randomState(model, rng, q, v);
    for (int i = 0; i < model.nq(); ++i) d->qpos[map.q[i]] = q(i);
    for (int i = 0; i < nv; ++i) d->qvel[map.v[i]] = v(i);
    mj_forward(m, d.get());
    update(model, data, q, v);

    // Mass matrix.
    mj_fullM(m, fullM.data(), d->qM);
    for (int i = 0; i < nv; ++i)
      for (int k = 0; k < nv; ++k) Mmj(i, k) = fullM[map.v[i] * nv + map.v[k]];
    EXPECT_LT(maxAbs(data.M - Mmj), tol) << "mass matrix, trial " << t << "\nours\n"
                                         << data.M << "\nmujoco\n"
                                         << Mmj;
    // Bias forces (Coriolis, centrifugal, gravity).
    Eigen::VectorXd bias(nv);
    for (int i = 0; i < nv; ++i) bias(i) = d->qfrc_bias[map.v[i]];
    EXPECT_LT(maxAbs(data.nle - bias), tol)
        << "bias forces, trial " << t << "\nours " << data.nle.transpose() << "\nmujoco "
        << bias.transpose();
    // Every link frame: pose and Jacobian at its origin (mj_jacBody) and at a random point
    // (mj_jac).
    for (int f = 0; f < static_cast<int>(model.frames().size()); ++f) {
      const Frame& fr = model.frames()[f];
      const Body& body = model.bodies()[fr.body];
      // Moving links are MuJoCo bodies of the same name; fixed-joint links are fused into
      // the body that moves them (in MuJoCo as here).
      const int b = mj_name2id(m, mjOBJ_BODY, body.name.c_str());
      ASSERT_GE(b, 0) << body.name;
      const bool is_body_frame = fr.name == body.name;
      const Placement X = framePlacement(model, data, f);
      const Placement& Xb = data.oMb[fr.body];
      Eigen::Matrix3d Rmj;
      Eigen::Vector3d pmj;
      for (int r = 0; r < 3; ++r) {
        pmj(r) = d->xpos[3 * b + r];
        for (int c = 0; c < 3; ++c) Rmj(r, c) = d->xmat[9 * b + 3 * r + c];
      }
      EXPECT_LT((Xb.p - pmj).cwiseAbs().maxCoeff(), tol) << body.name;
      EXPECT_LT((Xb.R - Rmj).cwiseAbs().maxCoeff(), tol) << body.name;
      if (is_body_frame) {
        EXPECT_LT((X.p - Xb.p).norm() + (X.R - Xb.R).norm(), 1e-15);
      }

      frameJacobian(model, data, f, J);
      if (is_body_frame) {
        mj_jacBody(m, d.get(), jacp.data(), jacr.data(), b);
      } else {
        mj_jac(m, d.get(), jacp.data(), jacr.data(), X.p.data(), b);
      }
      Eigen::MatrixXd Jmj(6, nv);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < nv; ++k) {
          Jmj(r, k) = jacp[r * nv + map.v[k]];
          Jmj(3 + r, k) = jacr[r * nv + map.v[k]];
        }
      EXPECT_LT(maxAbs(J - Jmj), tol) << "frame Jacobian of " << fr.name << ", trial " << t;
      // Frame velocity = J v.
      EXPECT_LT(maxAbs(frameVelocity(model, data, f) - J * v), tol) << fr.name;

      const Eigen::Vector3d pt = X.p + Eigen::Vector3d::Random() * 0.3;
      pointJacobian(model, data, fr.body, pt, Jp);
      mj_jac(m, d.get(), jacp.data(), nullptr, pt.data(), b);
      Eigen::MatrixXd Jpmj(3, nv);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < nv; ++k) Jpmj(r, k) = jacp[r * nv + map.v[k]];
      EXPECT_LT(maxAbs(Jp - Jpmj), tol) << "point Jacobian on " << fr.name;
    }
  }
}

TEST(RbdVsMujoco, Tron1UrdfMassMatrixBiasJacobians) {
  const std::string urdf = readFile(test::tron1UrdfPath());
  ASSERT_FALSE(urdf.empty());
  const RobotModel model = RobotModel::fromUrdfString(urdf);
  MjModelPtr m = loadUrdfInMujoco(urdf, "base_Link", "tron1");
  ASSERT_TRUE(m);
  ASSERT_EQ(m->nv, 14);
  std::mt19937 rng(7);
  compareWithMujoco(model, m.get(), 50, rng, 1e-9);
}

TEST(RbdVsMujoco, RandomUrdfTrees) {
  std::mt19937 rng(2024);
  int compared = 0;
  for (int tree = 0; tree < 40; ++tree) {
    test::RandomTreeOptions opt;
    opt.num_links = 4 + tree % 12;
    const std::string urdf = test::randomUrdf(rng, opt);
    const RobotModel model = RobotModel::fromUrdfString(urdf);
    MjModelPtr m = loadUrdfInMujoco(urdf, "link0", "tree" + std::to_string(tree));
    ASSERT_TRUE(m) << urdf;
    compareWithMujoco(model, m.get(), 5, rng, 1e-9);
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "failing tree:\n" << urdf;
      return;
    }
    ++compared;
  }
  EXPECT_EQ(compared, 40);
}

// A deep chain (depth 6, every joint type) with prismatic joints and fixed links in the middle.
TEST(RbdVsMujoco, DeepChainAllJointTypes) {
  std::mt19937 rng(99);
  test::RandomTreeOptions opt;
  opt.num_links = 7;  // depth 6
  opt.chain = true;
  for (int k = 0; k < 10; ++k) {
    const std::string urdf = test::randomUrdf(rng, opt);
    const RobotModel model = RobotModel::fromUrdfString(urdf);
    MjModelPtr m = loadUrdfInMujoco(urdf, "link0", "chain" + std::to_string(k));
    ASSERT_TRUE(m);
    compareWithMujoco(model, m.get(), 5, rng, 1e-9);
  }
}

// The project's MJCF describes the same robot as the URDF: same mass matrix (up to the MJCF's
// joint armature), same bias forces, at random states.
TEST(RbdVsMujoco, Tron1MjcfMatchesUrdf) {
  const RobotModel model = RobotModel::fromUrdfFile(test::tron1UrdfPath());
  char err[1024] = {0};
  const std::string path = std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.xml";
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)));
  ASSERT_TRUE(m) << err;
  ASSERT_EQ(m->nv, model.nv());
  ASSERT_EQ(m->nu, 8);
  MjDataPtr d(mj_makeData(m.get()));
  RobotData data(model);
  // Free joint first, then the joints in the model's (SDK) order.
  for (const auto& j : model.joints()) {
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, j.name.c_str());
    ASSERT_GE(id, 0) << j.name;
    EXPECT_EQ(m->jnt_qposadr[id], j.idx_q) << j.name;
    EXPECT_EQ(m->jnt_dofadr[id], j.idx_v) << j.name;
    // Motor limits = URDF effort limits.
    const int a = mj_name2id(m.get(), mjOBJ_ACTUATOR,
                             (j.name.substr(0, j.name.size() - 5) + "Motor").c_str());
    ASSERT_GE(a, 0) << j.name;
    EXPECT_EQ(m->actuator_ctrlrange[2 * a + 1], j.effort_limit);
    EXPECT_EQ(m->actuator_ctrlrange[2 * a], -j.effort_limit);
    EXPECT_EQ(m->actuator_gear[6 * a], 1.0);
    if (j.type == JointType::kRevolute) {
      EXPECT_EQ(m->jnt_range[2 * id], j.lower);
      EXPECT_EQ(m->jnt_range[2 * id + 1], j.upper);
    }
  }
  std::mt19937 rng(3);
  Eigen::VectorXd q, v;
  const int nv = model.nv();
  std::vector<mjtNum> fullM(nv * nv);
  for (int t = 0; t < 20; ++t) {
    test::randomState(model, rng, q, v);
    for (int i = 0; i < model.nq(); ++i) d->qpos[i] = q(i);
    for (int i = 0; i < nv; ++i) d->qvel[i] = v(i);
    mj_forward(m.get(), d.get());
    update(model, data, q, v);
    mj_fullM(m.get(), fullM.data(), d->qM);
    Eigen::MatrixXd Mmj = Eigen::Map<Eigen::MatrixXd>(fullM.data(), nv, nv).transpose();
    for (int k = 0; k < nv; ++k) Mmj(k, k) -= m->dof_armature[k];
    EXPECT_LT(maxAbs(data.M - Mmj), 1e-9);
    const Eigen::VectorXd bias = Eigen::Map<Eigen::VectorXd>(d->qfrc_bias, nv);
    EXPECT_LT(maxAbs(data.nle - bias), 1e-9);
  }
  // The IMU site sits at the base origin.
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "imu");
  ASSERT_GE(site, 0);
  const Placement base = framePlacement(model, data, model.frameId("base_Link"));
  EXPECT_LT((Eigen::Map<Eigen::Vector3d>(d->site_xpos + 3 * site) - base.p).norm(), 1e-12);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SENSOR, "quat"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SENSOR, "gyro"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SENSOR, "acc"), 0);
}

// The scenes load, hold the Table I friction per pair exactly, and the robot stands on its
// wheels: at rest on flat ground the contact normal force equals the weight.
TEST(RbdVsMujoco, ScenesLoadWithPairFriction) {
  struct Expect {
    const char* file;
    std::vector<std::pair<std::string, double>> pairs;
  };
  const std::vector<Expect> scenes = {
      {"scene_flat.xml", {{"wheel_L_ground", 0.8}, {"wheel_R_ground", 0.8}}},
      {"scene_scooting.xml",
       {{"wheel_L_ground", 0.8},
        {"wheel_R_ground", 0.8},
        {"wheel_L_object", 1.0},
        {"wheel_R_object", 1.0},
        {"object_ground", 0.3}}},
      {"scene_desk.xml",
       {{"wheel_L_ground", 0.8},
        {"wheel_R_ground", 0.8},
        {"wheel_L_object", 1.0},
        {"wheel_R_object", 1.0},
        {"object_ground", 0.3}}},
  };
  for (const auto& s : scenes) {
    char err[1024] = {0};
    const std::string path = std::string(PEDI_SOURCE_DIR) + "/models/tron1/" + s.file;
    MjModelPtr m(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)));
    ASSERT_TRUE(m) << s.file << ": " << err;
    EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001) << s.file;
    EXPECT_EQ(m->npair, static_cast<int>(s.pairs.size())) << s.file;
    for (const auto& [name, mu] : s.pairs) {
      const int p = mj_name2id(m.get(), mjOBJ_PAIR, name.c_str());
      ASSERT_GE(p, 0) << s.file << " pair " << name;
      EXPECT_EQ(m->pair_friction[5 * p], mu) << name;
      EXPECT_EQ(m->pair_friction[5 * p + 1], mu) << name;
    }
    if (std::string(s.file).find("scooting") != std::string::npos ||
        std::string(s.file).find("desk") != std::string::npos) {
      const int b = mj_name2id(m.get(), mjOBJ_BODY, "object");
      ASSERT_GE(b, 0);
      EXPECT_DOUBLE_EQ(m->body_mass[b],
                       std::string(s.file).find("scooting") != std::string::npos ? 4.0 : 1.0);
    }
  }
}

// Standing still on flat ground: with the joints held by PD to q = 0, the robot settles on its
// wheels and the total vertical contact force equals the weight (robot bodies + nothing else).
TEST(RbdVsMujoco, FlatSceneStandsOnWheels) {
  char err[1024] = {0};
  const std::string path = std::string(PEDI_SOURCE_DIR) + "/models/tron1/scene_flat.xml";
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)));
  ASSERT_TRUE(m) << err;
  MjDataPtr d(mj_makeData(m.get()));
  // Keep the base upright and centred: only its height is left free (the horizontal and
  // rotational base dofs are reset every step).
  d->qpos[2] = 0.9068 + 0.002;
  for (int step = 0; step < 1500; ++step) {
    for (int k = 0; k < 8; ++k) {
      const int j = 7 + k;
      d->ctrl[k] = -600.0 * d->qpos[j] - 10.0 * d->qvel[6 + k];
      if (k == 3 || k == 7) d->ctrl[k] = -2.0 * d->qvel[6 + k];
    }
    mj_step(m.get(), d.get());
    d->qpos[0] = d->qpos[1] = 0.0;
    d->qpos[3] = 1.0;
    d->qpos[4] = d->qpos[5] = d->qpos[6] = 0.0;
    for (int k : {0, 1, 3, 4, 5}) d->qvel[k] = 0.0;
  }
  // Base height settles at wheel radius + leg height (docs/tron1.md sec. 1.2: 0.9068 m) up to
  // penetration and joint sag.
  EXPECT_NEAR(d->qpos[2], 0.9068, 0.02);
  double fz = 0.0;
  for (int c = 0; c < d->ncon; ++c) {
    mjtNum f[6];
    mj_contactForce(m.get(), d.get(), c, f);
    fz += f[0] * std::abs(d->contact[c].frame[2]);  // normal force times |n_z|
  }
  double mass = 0.0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  EXPECT_NEAR(mass, 22.273, 1e-9);
  EXPECT_NEAR(fz, mass * 9.81, 0.05 * mass * 9.81);
  EXPECT_GE(d->ncon, 2);
  // IMU at rest: the accelerometer reads the specific force +g along +z of the upright base
  // (docs/tron1.md sec. 5), the framequat is the base orientation (w, x, y, z).
  mj_forward(m.get(), d.get());
  const int acc = mj_name2id(m.get(), mjOBJ_SENSOR, "acc");
  const int quat = mj_name2id(m.get(), mjOBJ_SENSOR, "quat");
  ASSERT_GE(acc, 0);
  ASSERT_GE(quat, 0);
  const mjtNum* a = d->sensordata + m->sensor_adr[acc];
  const mjtNum* qs = d->sensordata + m->sensor_adr[quat];
  // (x, y are not zero: the base is held upright by resetting it, and the COM is 2 cm ahead of
  // the wheel axles, so the robot is about to tip.)
  EXPECT_NEAR(a[2], 9.81, 0.2);
  EXPECT_NEAR(qs[0], 1.0, 1e-9);
}

}  // namespace
}  // namespace pedi::rbd

namespace pedi::rbd {
namespace {

// The desk blocks the standing torso but not a leg: with the robot standing (q = 0) under the
// desk top, the base collision box hits the desk top; standing in front of it, it does not; the
// legs' collision shapes (bounding spheres) stay below the top's underside.
TEST(RbdVsMujoco, DeskTopBlocksTheTorso) {
  char err[1024] = {0};
  const std::string path = std::string(PEDI_SOURCE_DIR) + "/models/tron1/scene_desk.xml";
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)));
  ASSERT_TRUE(m) << err;
  MjDataPtr d(mj_makeData(m.get()));
  const int base_geom = mj_name2id(m.get(), mjOBJ_GEOM, "base_collision");
  const int top = mj_name2id(m.get(), mjOBJ_GEOM, "desk_top");
  ASSERT_GE(base_geom, 0);
  ASSERT_GE(top, 0);
  auto touches = [&](int g1, int g2) {
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if ((con.geom1 == g1 && con.geom2 == g2) || (con.geom1 == g2 && con.geom2 == g1))
        return con.dist < 0.0;
    }
    return false;
  };
  d->qpos[2] = 0.9068;  // wheels on the floor at q = 0 (docs/tron1.md sec. 1.2)
  d->qpos[0] = 1.1;     // under the desk top (desk at x = 1.1)
  mj_forward(m.get(), d.get());
  EXPECT_TRUE(touches(base_geom, top)) << "the standing torso fits under the desk";
  d->qpos[0] = 0.0;  // in front of the desk (its top starts at x = 0.7)
  mj_forward(m.get(), d.get());
  EXPECT_FALSE(touches(base_geom, top));
  // The legs fit under it: the highest leg collision point at q = 0 is below its underside.
  const double underside = d->geom_xpos[3 * top + 2] - m->geom_size[3 * top + 2];
  EXPECT_NEAR(underside, 0.76, 1e-12);
  for (const char* g :
       {"abad_L_collision", "hip_L_collision", "knee_L_collision", "wheel_L_collision"}) {
    const int id = mj_name2id(m.get(), mjOBJ_GEOM, g);
    ASSERT_GE(id, 0) << g;
    EXPECT_LT(d->geom_xpos[3 * id + 2] + m->geom_rbound[id], underside) << g;
  }
  // The object lies on the floor under the desk top.
  const int obj = mj_name2id(m.get(), mjOBJ_BODY, "object");
  EXPECT_LT(d->xpos[3 * obj + 2] + 0.01, underside - 0.5);
}

}  // namespace
}  // namespace pedi::rbd
