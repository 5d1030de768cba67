// The WBC's torques against MuJoCo's inverse dynamics (mj_inverse) on the project's Tron1 MJCF:
// with the WBC's qdd and contact forces applied at the wheel contact points, MuJoCo's
// generalised force must be S^T tau (zero on the floating base, tau on the joints).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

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
    ASSERT_EQ(c.status, WbcStatus::Ok);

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

}  // namespace
}  // namespace pedi
