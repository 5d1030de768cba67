// Physics of the generated models: momentum balance, rolling, contact-frame geometry, the
// semi-implicit step, and the planar models as restrictions of the 3D model.
#include <gtest/gtest.h>

#include "pedi/model/trb_model.hpp"
#include "sampling.hpp"
#include "trb_reference.hpp"

namespace {

using namespace pedi;
using Vec3 = Eigen::Vector3d;
using test::TrbReference;

// With lambda = 0 the linear momentum changes by gravity only, and the angular momentum about
// the world origin (torso I w, bodies p x m v, wheel spin I_w phi_dot a) by gravity's moment
// plus sum_i I_w phi_dot_i a_dot_i (the gyroscopic term the TRB model neglects; docs/model.md).
TEST(TrbPhysics, MomentumBalanceWithZeroGroundForces) {
  const TrbParams p = TrbParams::tron1();
  TrbModel model(p);
  TrbReference ref{p};
  test::Sampler s(11);
  const Vec3 g(0, 0, -p.gravity_mps2);
  for (int trial = 0; trial < 200; ++trial) {
    const auto x = s.trbState(p);
    auto u = s.trbInput();
    u.segment<3>(trb::grf(0)).setZero();
    u.segment<3>(trb::grf(1)).setZero();
    const Eigen::Matrix<double, 14, 1> a = model.qdd(x, u);
    // Linear momentum rate.
    Vec3 dP = p.torso_mass_kg * a.segment<3>(trb::kTorsoPos);
    double m_total = p.torso_mass_kg;
    for (int i = 0; i < 2; ++i) {
      dP += p.wheel_mass_kg * a.segment<3>(trb::wheelPos(i));
      m_total += p.wheel_mass_kg;
    }
    ASSERT_LE((dP - m_total * g).norm(), 1e-8 * m_total * p.gravity_mps2);

    // Angular momentum rate, from the generated accelerations.
    const Vec3 th = x.segment<3>(trb::kTorsoEuler),
               thd = x.segment<3>(trb::kVel + trb::kTorsoEuler);
    const Eigen::Matrix3d R = TrbReference::rotation(th), E = TrbReference::eulerRateMap(th);
    const Vec3 w = E * thd;
    const Vec3 w_dot = E * a.segment<3>(trb::kTorsoEuler) + TrbReference::eulerRateBias(th, thd);
    const Eigen::Matrix3d I_W = R * p.torso_inertia_B * R.transpose();
    const Vec3 p_t = x.segment<3>(trb::kTorsoPos), v_t = x.segment<3>(trb::kVel + trb::kTorsoPos);
    // d/dt (I_W w) = I_W w_dot + w x I_W w;  d/dt (p x m v) = p x m a (v x v = 0).
    Vec3 dL =
        I_W * w_dot + w.cross(I_W * w) + p.torso_mass_kg * p_t.cross(a.segment<3>(trb::kTorsoPos));
    Vec3 expected = p_t.cross(p.torso_mass_kg * g);
    double scale = (I_W * w_dot).norm() + 1.0;
    for (int i = 0; i < 2; ++i) {
      const TrbReference::Wheel wh = ref.wheel(x, i);
      const Vec3 p_w = x.segment<3>(trb::wheelPos(i));
      const double phid = x(trb::kVel + trb::wheelAngle(i)), phidd = a(trb::wheelAngle(i));
      dL += p.wheel_mass_kg * p_w.cross(a.segment<3>(trb::wheelPos(i))) +
            p.wheel_spin_inertia_kgm2 * (phidd * wh.a + phid * wh.a_dot);
      expected += p_w.cross(p.wheel_mass_kg * g) + p.wheel_spin_inertia_kgm2 * phid * wh.a_dot;
      scale += std::abs(p.wheel_spin_inertia_kgm2 * phidd);
    }
    (void)v_t;
    ASSERT_LE((dL - expected).norm(), 1e-8 * scale) << "trial " << trial;
  }
}

TEST(TrbPhysics, PureRollingHasZeroContactVelocity) {
  const TrbParams p = TrbParams::tron1();
  TrbModel model(p);
  test::Sampler s(12);
  for (int trial = 0; trial < 200; ++trial) {
    auto x = s.trbState(p);
    for (int i = 0; i < 2; ++i) {
      const WheelContactFrame c = model.contact(x, i);
      const double phid = s.uniform(-20, 20);
      x(trb::kVel + trb::wheelAngle(i)) = phid;
      x.segment<3>(trb::kVel + trb::wheelPos(i)) =
          phid * p.wheel_radius_m * c.R_world_contact.col(0);
    }
    for (int i = 0; i < 2; ++i) EXPECT_LE(model.contact(x, i).v_contact_world.norm(), 1e-12);
    // Any other wheel velocity slips.
    x(trb::kVel + trb::wheelPos(0)) += 0.1;
    EXPECT_GT(model.contact(x, 0).v_contact_world.norm(), 0.05);
  }
}

TEST(TrbPhysics, ContactFrameIsRightHandedOrthonormalAndAxisIsLegPlaneNormal) {
  TrbParams p = TrbParams::tron1();
  p.terrain_normal_W = Vec3(0.1, 0.05, 1.0).normalized();
  TrbModel model(p);
  test::Sampler s(13);
  for (int trial = 0; trial < 200; ++trial) {
    const auto x = s.trbState(p);
    const Eigen::Matrix3d R = TrbReference::rotation(x.segment<3>(trb::kTorsoEuler));
    for (int i = 0; i < 2; ++i) {
      const WheelContactFrame c = model.contact(x, i);
      EXPECT_LE(
          (c.R_world_contact.transpose() * c.R_world_contact - Eigen::Matrix3d::Identity()).norm(),
          1e-12);
      EXPECT_NEAR(c.R_world_contact.determinant(), 1.0, 1e-12);
      EXPECT_LE((c.R_world_contact.col(1) - c.axis).norm(), 1e-15);
      EXPECT_NEAR(c.R_world_contact.col(0).dot(p.terrain_normal_W), 0.0, 1e-12);  // x in terrain
      // The axis is perpendicular to x_B (it rotates about the hip-roll axis) and the wheel
      // centre sits delta along it from the hip-roll axis point.
      EXPECT_NEAR(c.axis.dot(R.col(0)), 0.0, 1e-12);
      const Vec3 abad_W = x.segment<3>(trb::kTorsoPos) + R * p.abad_point_B[i];
      const Vec3 d = x.segment<3>(trb::wheelPos(i)) - abad_W;
      EXPECT_NEAR(c.axis.dot(d - d.dot(R.col(0)) * R.col(0)), p.wheel_lateral_offset_m[i], 1e-12);
      EXPECT_NEAR((x.segment<3>(trb::wheelPos(i)) - c.p_contact_world).norm(), p.wheel_radius_m,
                  1e-12);
    }
  }
  // At stance on flat ground the contact frame is the torso frame and the contact is on z = 0.
  TrbModel flat(TrbParams::tron1());
  const auto x0 = trbStandingState(flat.params());
  for (int i = 0; i < 2; ++i) {
    const WheelContactFrame c = flat.contact(x0, i);
    EXPECT_LE((c.R_world_contact - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(c.p_contact_world.z(), 0.0, 1e-12);
    EXPECT_NEAR(c.hip_roll_rad, 0.0, 1e-12);
  }
}

TEST(TrbPhysics, SemiImplicitEulerStep) {
  const TrbParams p = TrbParams::tron1();
  TrbModel model(p);
  test::Sampler s(14);
  const auto x = s.trbState(p);
  const auto u = s.trbInput();
  const double dt = 0.02;
  const auto a = model.qdd(x, u);
  const auto xn = model.step(x, u, dt);
  const Eigen::VectorXd v_next = x.tail<14>() + dt * a;
  EXPECT_LE((xn.tail<14>() - v_next).norm(), 1e-12);
  EXPECT_LE((xn.head<14>() - (x.head<14>() + dt * v_next)).norm(), 1e-12);
}

// Laterally symmetric parameters whose torso inertia has no products: then the 3D model
// decouples exactly into the planar ones (Tron1's torso COM sits 0.1 mm off the mid-plane).
TrbParams planarCompatible() {
  TrbParams p = TrbParams::tron1();
  for (auto* v : {&p.abad_point_B, &p.wheel_centre_stance_B}) {
    (*v)[1] = (*v)[0];
    (*v)[1].y() = -(*v)[0].y();
  }
  const Eigen::Vector3d principal = p.torso_inertia_B.diagonal();
  p.torso_inertia_B = principal.asDiagonal();
  return p;
}

TEST(PlanarModels, SagittalEqualsSymmetric3D) {
  const TrbParams p = planarCompatible();
  TrbModel trb3(p);
  SagittalTrboModel sag(p);
  test::Sampler s(15);
  for (int trial = 0; trial < 100; ++trial) {
    // Symmetric 3D state: zero roll / yaw, both wheels at the same x, z, mirrored in y, with the
    // leg axis along y_B (wheel centre delta outboard of the hip-roll axis).
    const double pitch = s.uniform(-0.5, 0.5);
    const Eigen::Matrix3d R = TrbReference::rotation(Vec3(0, pitch, 0));
    Eigen::Matrix<double, 28, 1> x = Eigen::Matrix<double, 28, 1>::Zero();
    x.segment<3>(0) = Vec3(s.uniform(-1, 1), 0.0, s.uniform(0.6, 0.8));
    x(4) = pitch;
    const double bx = s.uniform(-0.15, 0.15), bz = s.uniform(-0.7, -0.5);
    for (int i = 0; i < 2; ++i) {
      const Vec3 wB(bx, p.abad_point_B[i].y() + p.wheel_lateral_offset_m[i], bz);
      x.segment<3>(trb::wheelPos(i)) = x.segment<3>(0) + R * wB;
    }
    const Vec3 v_t(s.uniform(-1, 1), 0, s.uniform(-1, 1));
    const Vec3 v_w(s.uniform(-1, 1), 0, s.uniform(-1, 1));
    const double pitch_rate = s.uniform(-1, 1), phid = s.uniform(-5, 5);
    x.segment<3>(14) = v_t;
    x(14 + 4) = pitch_rate;
    for (int i = 0; i < 2; ++i) {
      x.segment<3>(14 + trb::wheelPos(i)) = v_w;
      x(14 + trb::wheelAngle(i)) = phid;
    }
    // Lateral velocities must match for the symmetric wheels; rotation about y moves y_B nowhere.
    const double fx = s.uniform(-50, 50), fz = s.uniform(50, 150), tau = s.uniform(-10, 10);
    const double lx = s.uniform(-50, 50), lz = s.uniform(50, 150);
    Eigen::Matrix<double, 14, 1> u = Eigen::Matrix<double, 14, 1>::Zero();
    for (int i = 0; i < 2; ++i) {
      u.segment<3>(trb::legForce(i)) = Vec3(fx / 2, 0, fz / 2);
      u(trb::wheelTorque(i)) = tau / 2;
      u.segment<3>(trb::grf(i)) = Vec3(lx / 2, 0, lz / 2);
    }
    const auto a3 = trb3.qdd(x, u);
    Eigen::Matrix<double, 14, 1> xs;
    xs << x(0), x(2), x(4), x(6), x(8), x(9), 0.3, v_t.x(), v_t.z(), pitch_rate, v_w.x(), v_w.z(),
        phid, 0.0;
    Eigen::Matrix<double, 6, 1> us;
    us << fx, fz, tau, lx, lz, 0.0;
    const auto a2 = sag.qdd(xs, us);
    const double tol = 1e-10 * (1 + a3.cwiseAbs().maxCoeff());
    EXPECT_NEAR(a2(sagittal::kTorsoX), a3(0), tol);
    EXPECT_NEAR(a2(sagittal::kTorsoZ), a3(2), tol);
    EXPECT_NEAR(a2(sagittal::kPitch), a3(4), tol);
    EXPECT_NEAR(a2(sagittal::kWheelX), a3(6), tol);
    EXPECT_NEAR(a2(sagittal::kWheelZ), a3(8), tol);
    EXPECT_NEAR(a2(sagittal::kWheelAngle), a3(9), tol);
    EXPECT_NEAR(a3(3), 0.0, tol);  // no roll
    EXPECT_NEAR(a3(5), 0.0, tol);  // no yaw
    EXPECT_NEAR(a3(1), 0.0, tol);  // no lateral motion
    // Object: pushed back by the wheels' force on it.
    EXPECT_NEAR(a2(sagittal::kObjectX), -lx / p.object_mass_kg, 1e-12);
  }
}

TEST(PlanarModels, FrontalEqualsPlanar3D) {
  TrbParams p = planarCompatible();
  p.wheel_on_object = {false, true};
  TrbModel trb3(p);
  FrontalTrboModel fro(p);
  test::Sampler s(16);
  for (int trial = 0; trial < 100; ++trial) {
    // Frontal-plane 3D state: zero pitch / yaw, wheels at the torso's x, any y-z placement.
    const double roll = s.uniform(-0.4, 0.4);
    const Eigen::Matrix3d R = TrbReference::rotation(Vec3(roll, 0, 0));
    Eigen::Matrix<double, 28, 1> x = Eigen::Matrix<double, 28, 1>::Zero();
    x.segment<3>(0) = Vec3(0.0, s.uniform(-1, 1), s.uniform(0.6, 0.8));
    x(3) = roll;
    for (int i = 0; i < 2; ++i) {
      Vec3 wB = p.wheel_centre_stance_B[i] + Vec3(0, s.uniform(-0.1, 0.1), s.uniform(-0.1, 0.1));
      wB.x() = 0.0;
      x.segment<3>(trb::wheelPos(i)) = x.segment<3>(0) + R * wB;
      x.segment<3>(trb::wheelPos(i)).x() = 0.0;
    }
    for (int k : {1, 2}) x(14 + k) = s.uniform(-1, 1);
    x(14 + 3) = s.uniform(-1, 1);
    for (int i = 0; i < 2; ++i)
      for (int k : {1, 2}) x(14 + trb::wheelPos(i) + k) = s.uniform(-1, 1);
    Eigen::Matrix<double, 14, 1> u = Eigen::Matrix<double, 14, 1>::Zero();
    Eigen::Matrix<double, 9, 1> uf;
    for (int i = 0; i < 2; ++i) {
      const double fy = s.uniform(-50, 50), fz = s.uniform(50, 150);
      const double ly = s.uniform(-50, 50), lz = s.uniform(50, 150);
      u.segment<3>(trb::legForce(i)) = Vec3(0, fy, fz);
      u.segment<3>(trb::grf(i)) = Vec3(0, ly, lz);
      uf.segment<2>(frontal::legForce(i)) << fy, fz;
      uf.segment<2>(frontal::grf(i)) << ly, lz;
    }
    const double fo = s.uniform(-20, 20);
    uf(frontal::kObjectFriction) = fo;
    const auto a3 = trb3.qdd(x, u);
    Eigen::Matrix<double, 16, 1> xf;
    xf << x(1), x(2), x(3), x(7), x(8), x(11), x(12), 0.1, x(15), x(16), x(17), x(21), x(22), x(25),
        x(26), 0.0;
    const auto a2 = fro.qdd(xf, uf);
    const double tol = 1e-10 * (1 + a3.cwiseAbs().maxCoeff());
    EXPECT_NEAR(a2(frontal::kTorsoY), a3(1), tol);
    EXPECT_NEAR(a2(frontal::kTorsoZ), a3(2), tol);
    EXPECT_NEAR(a2(frontal::kRoll), a3(3), tol);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(a2(frontal::wheelY(i)), a3(trb::wheelPos(i) + 1), tol);
      EXPECT_NEAR(a2(frontal::wheelZ(i)), a3(trb::wheelPos(i) + 2), tol);
    }
    EXPECT_NEAR(a3(4), 0.0, tol);  // no pitch
    EXPECT_NEAR(a3(5), 0.0, tol);  // no yaw
    EXPECT_NEAR(a2(frontal::kObjectY), (fo - u(trb::grf(1) + 1)) / p.object_mass_kg, 1e-12);
  }
}

TEST(Trbo1d, EqualsTrbPlusObject) {
  TrbParams p = TrbParams::tron1();
  p.wheel_on_object = {false, true};
  p.object_axis_W = Vec3(0, 1, 0);
  TrbModel trb3(p);
  Trbo1dModel trbo(p);
  test::Sampler s(17);
  for (int trial = 0; trial < 100; ++trial) {
    const auto x = s.trbState(p);
    const auto u = s.trbInput();
    Eigen::Matrix<double, 30, 1> xo;
    xo << x.head<14>(), 0.4, x.tail<14>(), -0.2;
    Eigen::Matrix<double, 15, 1> uo;
    const double fo = s.uniform(-10, 10);
    uo << u, fo;
    const auto a3 = trb3.qdd(x, u);
    const auto ao = trbo.qdd(xo, uo);
    EXPECT_LE((ao.head<14>() - a3).cwiseAbs().maxCoeff(), 1e-12 * (1 + a3.cwiseAbs().maxCoeff()));
    EXPECT_NEAR(ao(14), (fo - u(trb::grf(1) + 1)) / p.object_mass_kg, 1e-12);
  }
}

}  // namespace
