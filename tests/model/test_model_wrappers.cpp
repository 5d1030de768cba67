// Eigen wrappers: clear errors for bad input; TrbParams: Tron1 lumping and validation.
#include <gtest/gtest.h>

#include <limits>

#include "pedi/model/trb_model.hpp"

namespace {

using namespace pedi;

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ModelWrappers, WrongSizesAreReportedWithTheExpectedSize) {
  TrbModel m(TrbParams::tron1());
  const Eigen::VectorXd x = trbStandingState(m.params());
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(14);
  EXPECT_NE(errorOf([&] { m.qdd(Eigen::VectorXd::Zero(27), u); }).find("expected 28"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { m.qdd(x, Eigen::VectorXd::Zero(15)); }).find("expected 14"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { m.contact(Eigen::VectorXd::Zero(3), 0); }).find("state x"),
            std::string::npos);
  EXPECT_FALSE(errorOf([&] { m.contact(x, 2); }).empty());
  Trbo1dModel t(TrbParams::tron1());
  EXPECT_NE(errorOf([&] { t.qdd(x, u); }).find("expected 30"), std::string::npos);
}

TEST(ModelWrappers, NonFiniteInputsNameTheEntry) {
  TrbModel m(TrbParams::tron1());
  Eigen::VectorXd x = trbStandingState(m.params());
  Eigen::VectorXd u = Eigen::VectorXd::Zero(14);
  x(17) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf([&] { m.qdd(x, u); }).find("x[17]"), std::string::npos);
  x(17) = 0.0;
  u(3) = std::numeric_limits<double>::infinity();
  EXPECT_NE(errorOf([&] { m.step(x, u, 0.01); }).find("u[3]"), std::string::npos);
  u(3) = 0.0;
  EXPECT_NE(errorOf([&] { m.step(x, u, 0.0); }).find("dt"), std::string::npos);
  EXPECT_NE(errorOf([&] { m.step(x, u, std::nan("")); }).find("dt"), std::string::npos);
  EXPECT_TRUE(errorOf([&] { m.step(x, u, 0.01); }).empty());
}

TEST(TrbParamsTest, Tron1LumpingPreservesMassAndIsConsistent) {
  const TrbParams p = TrbParams::tron1();
  EXPECT_NEAR(p.totalMass(), 22.273, 1e-9);  // docs/tron1.md sec. 2 total
  EXPECT_NEAR(p.torso_mass_kg, 9.585 + 0.010 + 2 * (1.469 + 2.300), 1e-12);
  EXPECT_NEAR(p.wheel_mass_kg, 1.490 + 1.080, 1e-12);
  EXPECT_NEAR(p.wheel_radius_m, 0.127, 0.0);
  EXPECT_NEAR(p.wheel_lateral_offset_m[0], 0.0435, 1e-12);
  EXPECT_NEAR(p.wheel_lateral_offset_m[1], -0.0435, 1e-12);
  // The leg axis is +y_B at stance: the wheel centre is delta outboard of the abad axis.
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(p.wheel_centre_stance_B[i].y() - p.abad_point_B[i].y(), p.wheel_lateral_offset_m[i],
                1e-12);
  // Whole-robot COM at q = 0 is (-0.0016, 0.0001, -0.339) in base (docs/tron1.md sec. 1.2); the
  // lumped model moves the knee mass down onto the wheel centre, so its COM sits lower.
  const Eigen::Vector3d com_lumped =
      (p.torso_mass_kg * p.torso_com_in_base +
       p.wheel_mass_kg *
           (p.wheel_centre_stance_B[0] + p.wheel_centre_stance_B[1] + 2 * p.torso_com_in_base)) /
      p.totalMass();
  const TrbLumpingInput in = TrbParams::tron1LumpingInput();
  Eigen::Vector3d com_full = Eigen::Vector3d::Zero();
  double m = 0;
  for (const auto& b : in.torso_bodies) com_full += b.mass_kg * b.com_base, m += b.mass_kg;
  for (const auto& side : in.wheel_bodies)
    for (const auto& b : side) com_full += b.mass_kg * b.com_base, m += b.mass_kg;
  com_full /= m;
  EXPECT_NEAR(com_full.x(), -0.0016, 1e-4);
  EXPECT_NEAR(com_full.y(), 0.0001, 1e-4);
  EXPECT_NEAR(com_full.z(), -0.339, 1e-3);
  EXPECT_LT((com_lumped - com_full).norm(), 0.02);
  EXPECT_LT(com_lumped.z(), com_full.z());
  EXPECT_NO_THROW(p.validate());
}

TEST(TrbParamsTest, ValidationNamesTheBadField) {
  TrbParams p = TrbParams::tron1();
  p.wheel_mass_kg = 0.0;
  EXPECT_NE(errorOf([&] { p.validate(); }).find("wheel_mass_kg"), std::string::npos);
  p = TrbParams::tron1();
  p.torso_inertia_B(0, 0) = -1.0;
  EXPECT_NE(errorOf([&] { p.validate(); }).find("torso_inertia_B"), std::string::npos);
  p = TrbParams::tron1();
  p.torso_inertia_B = Eigen::Vector3d(1.0, 0.1, 0.1).asDiagonal();  // violates a+b >= c
  EXPECT_NE(errorOf([&] { p.validate(); }).find("triangle"), std::string::npos);
  p = TrbParams::tron1();
  p.terrain_normal_W = Eigen::Vector3d(0, 0, 2);
  EXPECT_NE(errorOf([&] { p.validate(); }).find("terrain_normal_W"), std::string::npos);
  p = TrbParams::tron1();
  p.wheel_radius_m = std::nan("");
  EXPECT_NE(errorOf([&] { TrbModel m(p); }).find("wheel_radius_m"), std::string::npos);
}

}  // namespace
