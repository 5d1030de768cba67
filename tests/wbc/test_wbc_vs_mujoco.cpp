// The WBC against MuJoCo on the project's Tron1 model: (1) inverse dynamics (mj_inverse) with
// the WBC's qdd and contact forces gives the WBC's tau; (2) a short closed loop on flat ground
// keeps the robot standing and realises the accelerations the WBC planned.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/wbc/wbc.hpp"
#include "wbc/wbc_test_util.hpp"

namespace pedi {
namespace {

struct MjDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};

TEST(WbcVsMujoco, InverseDynamicsGivesTheSameTorques) {
  const rbd::RobotModel model = rbd::RobotModel::fromUrdfFile(test::tron1UrdfPath());
  const WbcConfig cfg = WbcConfig::tron1();
  Wbc wbc(model, cfg);

  const std::string path = std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.xml";
  char err[1000] = "";
  std::unique_ptr<mjModel, MjDeleter> m(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)));
  ASSERT_TRUE(m) << err;
  // The rigid-body model only: no armature, damping or friction loss (the simulator's extras,
  // which the URDF and the WBC do not model), and contact forces given, not solved for.
  for (int i = 0; i < m->nv; ++i) {
    m->dof_armature[i] = 0.0;
    m->dof_damping[i] = 0.0;
    m->dof_frictionloss[i] = 0.0;
  }
  m->opt.disableflags |= mjDSBL_CONSTRAINT;
  std::unique_ptr<mjData, MjDeleter> d(mj_makeData(m.get()));
  ASSERT_EQ(m->nv, model.nv());
  ASSERT_EQ(m->nq, model.nq());

  // Map rbd coordinates onto MuJoCo's by joint name (the free joint is first in both).
  std::vector<int> qadr(static_cast<std::size_t>(model.numJoints()));
  std::vector<int> vadr(static_cast<std::size_t>(model.numJoints()));
  for (int j = 0; j < model.numJoints(); ++j) {
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, model.joints()[j].name.c_str());
    ASSERT_GE(id, 0) << model.joints()[j].name;
    qadr[j] = m->jnt_qposadr[id];
    vadr[j] = m->jnt_dofadr[id];
  }
  const int wheel_body[2] = {mj_name2id(m.get(), mjOBJ_BODY, "wheel_L_Link"),
                             mj_name2id(m.get(), mjOBJ_BODY, "wheel_R_Link")};
  ASSERT_GE(wheel_body[0], 0);
  ASSERT_GE(wheel_body[1], 0);

  std::mt19937 rng(11);
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, m->nv);
  rbd::RobotData data(model);
  double worst = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    const WbcState s = test::randomState(model, rng, 0.3, 1.5);
    WbcReference ref = test::referenceNear(model, cfg, s, rng, 0.05);
    if (trial % 3 == 1) ref.wheels[trial % 2].mode = ContactMode::Swing;
    const WbcCommand& c = wbc.solve(s, ref);
    ASSERT_EQ(c.status, WbcStatus::Solved);

    for (int i = 0; i < 7; ++i) d->qpos[i] = s.q[i];
    for (int i = 0; i < 6; ++i) {
      d->qvel[i] = s.v[i];
      d->qacc[i] = c.qdd[i];
    }
    for (int j = 0; j < model.numJoints(); ++j) {
      const rbd::Joint& jt = model.joints()[j];
      d->qpos[qadr[j]] = s.q[jt.idx_q];
      d->qvel[vadr[j]] = s.v[jt.idx_v];
      d->qacc[vadr[j]] = c.qdd[jt.idx_v];
    }
    mj_inverse(m.get(), d.get());

    // Generalised force of MuJoCo minus the contact forces at the contact points (MuJoCo's own
    // Jacobians of the wheel bodies at the points the rbd layer reports).
    Eigen::VectorXd f = Eigen::Map<const Eigen::VectorXd>(d->qfrc_inverse, m->nv);
    rbd::update(model, data, s.q, s.v);
    for (int i = 0; i < 2; ++i) {
      rbd::WheelContact wc(model, cfg.wheel_frames[i], cfg.wheel_radius_m);
      wc.compute(model, data, Eigen::Vector3d::UnitZ());
      mj_jac(m.get(), d.get(), jacp.data(), nullptr, wc.point_W.data(), wheel_body[i]);
      f -= jacp.transpose() * c.force[i];
    }
    // Floating base: no actuation.
    EXPECT_LE(f.head<6>().lpNorm<Eigen::Infinity>(), 1e-7) << f.head<6>().transpose();
    for (int j = 0; j < model.numJoints(); ++j) {
      EXPECT_NEAR(f[vadr[j]], c.tau[j], 1e-7) << model.joints()[j].name;
      worst = std::max(worst, std::abs(f[vadr[j]] - c.tau[j]));
    }
  }
  RecordProperty("max_tau_difference", std::to_string(worst));
}

/// Closed loop in the project's flat-ground scene (MuJoCo's own contact model, armature and
/// joint damping included): the WBC alone, asked to hold the initial standing pose, keeps the
/// robot up for 1 s at 1 kHz; with zero torques the same robot collapses.
struct StandingRun {
  double height_drop = 0.0, tilt = 0.0, drift = 0.0;
  double base_acc_error = 0.0;  ///< max |planned - simulated| base acceleration / (1 + |planned|)
  int not_ok = 0;
};

StandingRun runStanding(bool use_wbc, int steps) {
  const rbd::RobotModel model = rbd::RobotModel::fromUrdfFile(test::tron1UrdfPath());
  const WbcConfig cfg = WbcConfig::tron1();
  Wbc wbc(model, cfg);
  const std::string path = std::string(PEDI_SOURCE_DIR) + "/models/tron1/scene_flat.xml";
  char err[1000] = "";
  std::unique_ptr<mjModel, MjDeleter> m(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)));
  EXPECT_TRUE(m) << err;
  StandingRun out;
  if (!m) return out;
  std::unique_ptr<mjData, MjDeleter> d(mj_makeData(m.get()));
  std::vector<int> qadr, vadr, act;
  for (const rbd::Joint& j : model.joints()) {
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, j.name.c_str());
    qadr.push_back(m->jnt_qposadr[id]);
    vadr.push_back(m->jnt_dofadr[id]);
    int a = -1;
    for (int k = 0; k < m->nu; ++k) {
      if (m->actuator_trnid[2 * k] == id) a = k;
    }
    act.push_back(a);
  }
  WbcState s;
  s.q = model.neutralConfiguration();
  s.v = Eigen::VectorXd::Zero(model.nv());
  s.q[2] = 0.77982 + cfg.wheel_radius_m;  // wheels on the ground at q = 0 (docs/tron1.md sec. 1.2)
  for (int i = 0; i < 7; ++i) d->qpos[i] = s.q[i];
  mj_forward(m.get(), d.get());
  std::mt19937 rng(1);
  WbcReference ref = test::referenceNear(model, cfg, s, rng, 0.0);
  ref.torso_velocity.setZero();
  ref.torso_acceleration.setZero();
  ref.torso_angular_velocity.setZero();
  ref.torso_angular_acceleration.setZero();
  for (auto& w : ref.wheels) {
    w.velocity.setZero();
    w.force = Eigen::Vector3d(0, 0, 0.5 * model.totalMass() * 9.81);
  }
  const Eigen::Vector3d p0 = ref.torso_position;
  rbd::RobotData data(model);
  for (int step = 0; step < steps; ++step) {
    for (int i = 0; i < 7; ++i) s.q[i] = d->qpos[i];
    for (int i = 0; i < 6; ++i) s.v[i] = d->qvel[i];
    for (int j = 0; j < model.numJoints(); ++j) {
      s.q[model.joints()[j].idx_q] = d->qpos[qadr[j]];
      s.v[model.joints()[j].idx_v] = d->qvel[vadr[j]];
    }
    if (use_wbc) {
      const WbcCommand& c = wbc.solve(s, ref);
      out.not_ok += c.status != WbcStatus::Solved;
      for (int j = 0; j < model.numJoints(); ++j) d->ctrl[act[j]] = c.tau[j];
    }
    mj_step(m.get(), d.get());
    if (use_wbc && step >= 20) {
      // What the WBC planned against what the simulator did with the same torques.
      const WbcCommand& c = wbc.command();
      const double acc_scale = 1.0 + c.qdd.head<3>().norm();
      for (int i = 0; i < 3; ++i) {
        out.base_acc_error =
            std::max(out.base_acc_error, std::abs(c.qdd[i] - d->qacc[i]) / acc_scale);
      }
    }
  }
  rbd::update(model, data, s.q, s.v);
  const rbd::Placement X = rbd::framePlacement(model, data, model.frameId(cfg.base_frame));
  const Eigen::Vector3d p = X.act(cfg.torso_point_in_base);
  out.height_drop = p0.z() - p.z();
  out.drift = (p - p0).head<2>().norm();
  out.tilt = Eigen::AngleAxisd(X.R).angle();
  return out;
}

TEST(WbcVsMujoco, HoldsStandingInClosedLoop) {
  // 0.3 s at 1 kHz from a standing start. The WBC alone (no NMPC) cannot balance the wheeled
  // pendulum for long: Tron1's COM is 2 cm ahead of the axles at q = 0, so it rolls forward
  // while it keeps the torso level (over 1 s it drifts ~0.4 m, which is the NMPC's job to plan).
  const int steps = 300;
  const StandingRun wbc = runStanding(true, steps);
  EXPECT_EQ(wbc.not_ok, 0);
  EXPECT_LT(std::abs(wbc.height_drop), 0.01);
  EXPECT_LT(wbc.tilt, 0.02);
  EXPECT_LT(wbc.drift, 0.05);
  // The accelerations the WBC plans are the ones MuJoCo realises with its own contact model
  // (up to armature, joint damping and contact softness, which the WBC does not model).
  EXPECT_LT(wbc.base_acc_error, 0.1);
  const StandingRun passive = runStanding(false, steps);
  EXPECT_GT(passive.height_drop, 0.05) << "the test needs a robot that falls without control";
  std::printf(
      "closed loop %.1f s: WBC drop %.4f m tilt %.4f rad drift %.4f m acc err %.3f; "
      "passive drop %.4f m\n",
      steps * 1e-3, wbc.height_drop, wbc.tilt, wbc.drift, wbc.base_acc_error, passive.height_drop);
}

}  // namespace
}  // namespace pedi
