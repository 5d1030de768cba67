// Generated TRB code vs the independent hand-written implementation (trb_reference.hpp).
#include <gtest/gtest.h>

#include "pedi/generated/trb.hpp"
#include "pedi/model/trb_model.hpp"
#include "sampling.hpp"
#include "trb_reference.hpp"

namespace {

using pedi::TrbModel;
using pedi::TrbParams;
using pedi::test::TrbReference;

double relErr(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

TrbParams tiltedTron1() {
  TrbParams p = TrbParams::tron1();
  p.terrain_normal_W = Eigen::Vector3d(0.05, 0.1, 1.0).normalized();
  return p;
}

TEST(TrbReference, AccelerationsAgreeTo1e10) {
  for (const TrbParams& params : {TrbParams::tron1(), tiltedTron1()}) {
    TrbModel model(params);
    TrbReference ref{params};
    pedi::test::Sampler s(7);
    for (int trial = 0; trial < 500; ++trial) {
      const auto x = s.trbState(params);
      const auto u = s.trbInput();
      const Eigen::VectorXd gen = model.qdd(x, u);
      const Eigen::VectorXd hand = ref.qdd(x, u);
      ASSERT_LE(relErr(gen, hand), 1e-10) << "trial " << trial << "\n"
                                          << gen.transpose() << "\n"
                                          << hand.transpose();
    }
  }
}

TEST(TrbReference, ContactKinematicsAgreeTo1e10) {
  const TrbParams params = tiltedTron1();
  TrbModel model(params);
  TrbReference ref{params};
  pedi::test::Sampler s(8);
  for (int trial = 0; trial < 500; ++trial) {
    const auto x = s.trbState(params);
    for (int i = 0; i < 2; ++i) {
      const pedi::WheelContactFrame c = model.contact(x, i);
      const TrbReference::Wheel w = ref.wheel(x, i);
      EXPECT_LE((c.axis - w.a).norm(), 1e-10);
      EXPECT_LE((c.R_world_contact.col(0) - w.x).norm(), 1e-10);
      EXPECT_LE((c.R_world_contact.col(1) - w.y).norm(), 1e-10);
      EXPECT_LE((c.R_world_contact.col(2) - w.z).norm(), 1e-10);
      EXPECT_LE((c.p_contact_world - w.p_c).norm(), 1e-10);
      EXPECT_LE((c.v_contact_world - w.v_c).norm(), 1e-10);
      EXPECT_NEAR(c.hip_roll_rad, w.gamma, 1e-10);
    }
  }
}

TEST(TrbReference, ContactAccelerationAgreesTo1e10) {
  const TrbParams params = tiltedTron1();
  TrbModel model(params);
  TrbReference ref{params};
  pedi::test::Sampler s(9);
  double p[pedi::generated::kNumParams];
  params.toArray(p);
  for (int trial = 0; trial < 500; ++trial) {
    const auto x = s.trbState(params);
    const auto u = s.trbInput();
    double acc[6];
    pedi::generated::trb_contact_acc(x.data(), u.data(), p, acc);
    const TrbReference::Accel qdd = ref.qdd(x, u);
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d hand = ref.contactAcc(x, qdd, i);
      const Eigen::Vector3d gen = Eigen::Map<const Eigen::Vector3d>(acc + 3 * i);
      ASSERT_LE(relErr(gen, hand), 1e-10) << "wheel " << i << " trial " << trial;
    }
    double fl[6];
    pedi::generated::trb_contact_force_local(x.data(), u.data(), p, fl);
    for (int i = 0; i < 2; ++i) {
      const TrbReference::Wheel w = ref.wheel(x, i);
      Eigen::Matrix3d Rc;
      Rc << w.x, w.y, w.z;
      const Eigen::Vector3d hand = Rc.transpose() * u.segment<3>(pedi::trb::grf(i));
      ASSERT_LE(relErr(Eigen::Map<const Eigen::Vector3d>(fl + 3 * i), hand), 1e-10);
    }
  }
}

}  // namespace
