// RobotModel / RobotData on their own: Tron1 structure and limits, finite-difference checks of
// Jacobians and Jdot*v (wheel centre, rolling contact point), no allocation per tick, clear
// errors on malformed URDFs, and rbd::trbParamsFromUrdf against TrbParams::tron1().
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/alloc_counter.hpp"
#include "pedi/model/trb_params.hpp"
#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "rbd/rbd_test_util.hpp"

namespace pedi::rbd {
namespace {

const RobotModel& tron1() {
  static const RobotModel m = RobotModel::fromUrdfFile(test::tron1UrdfPath());
  return m;
}

TEST(RbdModel, Tron1StructureAndLimits) {
  const RobotModel& m = tron1();
  EXPECT_EQ(m.name(), "wheel_biped");
  EXPECT_EQ(m.nq(), 15);
  EXPECT_EQ(m.nv(), 14);
  EXPECT_EQ(m.numJoints(), 8);
  EXPECT_EQ(m.numBodies(), 9);  // limx_imu merged into base_Link
  const char* order[] = {"abad_L_Joint", "hip_L_Joint", "knee_L_Joint", "wheel_L_Joint",
                         "abad_R_Joint", "hip_R_Joint", "knee_R_Joint", "wheel_R_Joint"};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(m.joints()[i].name, order[i]);
    EXPECT_EQ(m.joints()[i].idx_q, 7 + i);
    EXPECT_EQ(m.joints()[i].idx_v, 6 + i);
    EXPECT_EQ(m.jointId(order[i]), i);
  }
  const Eigen::VectorXd eff = m.effortLimits(), vel = m.velocityLimits();
  const Eigen::VectorXd lo = m.lowerPositionLimits(), up = m.upperPositionLimits();
  for (int i = 0; i < 8; ++i) {
    const bool wheel = i % 4 == 3;
    EXPECT_EQ(eff(i), wheel ? 40.0 : 80.0);
    EXPECT_EQ(vel(i), wheel ? 40.0 : 15.0);
    if (wheel) {
      EXPECT_EQ(m.joints()[i].type, JointType::kContinuous);
      EXPECT_TRUE(std::isinf(lo(i)) && lo(i) < 0);
      EXPECT_TRUE(std::isinf(up(i)) && up(i) > 0);
    }
  }
  EXPECT_DOUBLE_EQ(lo(0), -0.38397);
  EXPECT_DOUBLE_EQ(up(0), 1.39626);
  EXPECT_DOUBLE_EQ(lo(4), -1.39626);          // abad_R mirrored
  EXPECT_DOUBLE_EQ(up(5), 1.012291);          // hip_R mirrored
  EXPECT_DOUBLE_EQ(lo(6), -1.361357);         // knee_R mirrored
  EXPECT_NEAR(m.totalMass(), 22.273, 1e-12);  // docs/tron1.md sec. 2 total
  // The IMU keeps its own frame on the base body.
  const Frame& imu = m.frames()[m.frameId("limx_imu")];
  EXPECT_EQ(imu.body, 0);
  EXPECT_FALSE(m.bodies()[0].name.empty());
  EXPECT_NEAR(m.bodies()[0].inertial.mass, 9.595, 1e-12);
}

TEST(RbdModel, Tron1ZeroPoseGeometryMatchesFacts) {
  const RobotModel& m = tron1();
  RobotData d(m);
  forwardKinematics(m, d, m.neutralConfiguration(), Eigen::VectorXd::Zero(m.nv()));
  // docs/tron1.md sec. 1.2 derived geometry.
  for (int s = 0; s < 2; ++s) {
    const double y = s == 0 ? 1.0 : -1.0;
    const char* w = s == 0 ? "wheel_L_Link" : "wheel_R_Link";
    const char* h = s == 0 ? "hip_L_Link" : "hip_R_Link";
    const char* k = s == 0 ? "knee_L_Link" : "knee_R_Link";
    EXPECT_LT(
        (framePlacement(m, d, m.frameId(w)).p - Eigen::Vector3d(-0.02144, y * 0.1485, -0.77982))
            .norm(),
        1e-12);
    EXPECT_LT(
        (framePlacement(m, d, m.frameId(h)).p - Eigen::Vector3d(-0.02144, y * 0.1255, -0.2602))
            .norm(),
        1e-12);
    EXPECT_LT(
        (framePlacement(m, d, m.frameId(k)).p - Eigen::Vector3d(-0.17144, y * 0.105, -0.52001))
            .norm(),
        1e-12);
  }
  // Whole-robot COM at q = 0 (docs/tron1.md sec. 1.2: (-0.0016, 0.0001, -0.339)).
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int b = 0; b < m.numBodies(); ++b) c += d.inertia_O[b].h;
  c /= m.totalMass();
  EXPECT_NEAR(c.x(), -0.0016, 1e-4);
  EXPECT_NEAR(c.y(), 0.0001, 1e-4);
  EXPECT_NEAR(c.z(), -0.339, 1e-3);
}

// Mass matrix is symmetric positive definite; its 3x3 linear block is m I (free flyer with
// world-frame linear velocity), and nle at v = 0 is the gravity force (nle_z = m g).
TEST(RbdModel, MassMatrixStructure) {
  const RobotModel& m = tron1();
  RobotData d(m);
  std::mt19937 rng(1);
  Eigen::VectorXd q, v;
  for (int t = 0; t < 10; ++t) {
    test::randomState(m, rng, q, v);
    update(m, d, q, v);
    EXPECT_LT((d.M - d.M.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(d.M);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
    EXPECT_LT((d.M.topLeftCorner<3, 3>() - m.totalMass() * Eigen::Matrix3d::Identity())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12);
    update(m, d, q, Eigen::VectorXd::Zero(m.nv()));
    EXPECT_NEAR(d.nle(2), m.totalMass() * 9.81, 1e-10);
    EXPECT_NEAR(d.nle(0), 0.0, 1e-12);
  }
}

// The COM and its Jacobian J_com = M.topRows(3) / m against the central difference.
TEST(RbdModel, CenterOfMassAndItsJacobian) {
  const RobotModel& m = tron1();
  RobotData d(m);
  std::mt19937 rng(23);
  Eigen::VectorXd q, v, qp(m.nq()), qm(m.nq());
  for (int t = 0; t < 10; ++t) {
    test::randomState(m, rng, q, v);
    update(m, d, q, v);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int b = 0; b < m.numBodies(); ++b) c += m.bodies()[b].inertial.mass * d.com_W[b];
    EXPECT_LT((centerOfMass(m, d) - c / m.totalMass()).norm(), 1e-14);
    const double h = 1e-6;
    m.integrate(q, v, h, qp);
    m.integrate(q, v, -h, qm);
    RobotData dp(m), dm(m);
    forwardKinematics(m, dp, qp, v);
    forwardKinematics(m, dm, qm, v);
    const Eigen::Vector3d vc = (centerOfMass(m, dp) - centerOfMass(m, dm)) / (2 * h);
    EXPECT_LT((d.M.topRows<3>() * v / m.totalMass() - vc).norm(), 1e-7);
  }
}

// q(t) = q0 (+) v t with constant v (the manifold integrator); FD of functions of q(t).
template <class F>
Eigen::MatrixXd centralDifference(const RobotModel& m, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& v, double h, F f) {
  Eigen::VectorXd qp(m.nq()), qm(m.nq());
  m.integrate(q, v, h, qp);
  m.integrate(q, v, -h, qm);
  return (f(qp) - f(qm)) / (2.0 * h);
}

TEST(RbdModel, FrameJacobianMatchesFiniteDifferences) {
  const RobotModel& m = tron1();
  RobotData d(m);
  std::mt19937 rng(5);
  Eigen::VectorXd q, v;
  Eigen::MatrixXd J(6, m.nv());
  for (int t = 0; t < 10; ++t) {
    test::randomState(m, rng, q, v);
    forwardKinematics(m, d, q, v);
    for (const char* name : {"wheel_L_Link", "knee_R_Link", "base_Link", "limx_imu"}) {
      const int f = m.frameId(name);
      frameJacobian(m, d, f, J);
      const Eigen::Vector3d vp_fd =
          centralDifference(m, q, v, 1e-6, [&](const Eigen::VectorXd& qq) {
            RobotData dd(m);
            forwardKinematics(m, dd, qq, v);
            return Eigen::MatrixXd(framePlacement(m, dd, f).p);
          });
      EXPECT_LT((J.topRows<3>() * v - vp_fd).norm(), 1e-7) << name;
      // Angular: R(t+h) R(t-h)^T ~ exp(2h [w]).
      Eigen::VectorXd qp(m.nq()), qm(m.nq());
      const double h = 1e-6;
      m.integrate(q, v, h, qp);
      m.integrate(q, v, -h, qm);
      RobotData dp(m), dm(m);
      forwardKinematics(m, dp, qp, v);
      forwardKinematics(m, dm, qm, v);
      const Eigen::Matrix3d dR =
          framePlacement(m, dp, f).R * framePlacement(m, dm, f).R.transpose();
      const Eigen::AngleAxisd aa(dR);
      const Eigen::Vector3d w_fd = aa.axis() * aa.angle() / (2.0 * h);
      EXPECT_LT((J.bottomRows<3>() * v - w_fd).norm(), 1e-6) << name;
    }
  }
}

// Jdot*v of the wheel centre and of a frame (classical acceleration at vdot = 0) against the
// central difference of J(q(t)) v along q(t) = q0 (+) v t.
TEST(RbdModel, JdotVFiniteDifferenceWheelCentreAndFrames) {
  const RobotModel& m = tron1();
  std::mt19937 rng(11);
  Eigen::VectorXd q, v;
  for (int t = 0; t < 20; ++t) {
    test::randomState(m, rng, q, v, 3.0);
    RobotData d(m);
    forwardKinematics(m, d, q, v);
    for (const char* name : {"wheel_L_Link", "wheel_R_Link", "hip_L_Link", "limx_imu"}) {
      const int f = m.frameId(name);
      const Vector6d a = frameClassicalAcceleration(m, d, f);
      const Eigen::VectorXd fd = centralDifference(m, q, v, 1e-5, [&](const Eigen::VectorXd& qq) {
        RobotData dd(m);
        forwardKinematics(m, dd, qq, v);
        Eigen::MatrixXd J(6, m.nv());
        frameJacobian(m, dd, f, J);
        return Eigen::MatrixXd(J * v);
      });
      EXPECT_LT((a - fd).norm(), 1e-6 * (1.0 + a.norm())) << name << "\n"
                                                          << a.transpose() << "\n"
                                                          << fd.transpose();
    }
  }
}

TEST(RbdModel, WheelContactFrameAndJdotVFiniteDifference) {
  const RobotModel& m = tron1();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q, v;
  for (int side = 0; side < 2; ++side) {
    WheelContact wc(m, side == 0 ? "wheel_L_Link" : "wheel_R_Link", 0.127);
    for (int t = 0; t < 20; ++t) {
      test::randomState(m, rng, q, v, 3.0);
      // Mostly-upright torso so the contact is below the wheel (the formulas hold anyway).
      const Eigen::Vector3d n = (Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 1.0)).normalized();
      RobotData d(m);
      forwardKinematics(m, d, q, v);
      wc.compute(m, d, n);
      ASSERT_FALSE(wc.degenerate);
      // Contact frame: orthonormal, right-handed, y = wheel axis, x perpendicular to n, z in
      // the plane of n and perpendicular to the axis.
      EXPECT_LT((wc.R_contact.transpose() * wc.R_contact - Eigen::Matrix3d::Identity()).norm(),
                1e-12);
      EXPECT_NEAR(wc.R_contact.determinant(), 1.0, 1e-12);
      EXPECT_LT((wc.R_contact.col(1) - wc.axis_W).norm(), 1e-15);
      EXPECT_NEAR(wc.R_contact.col(0).dot(n), 0.0, 1e-12);
      EXPECT_GT(wc.R_contact.col(2).dot(n), 0.0);
      EXPECT_LT((wc.point_W - (wc.centre_W - 0.127 * wc.R_contact.col(2))).norm(), 1e-15);
      // The wheel axis is the wheel joint axis (+y of the wheel link) in W.
      const Placement Xw = framePlacement(m, d, wc.frame);
      EXPECT_LT((wc.axis_W - Xw.R.col(1)).norm(), 1e-12);
      EXPECT_LT((wc.centre_W - Xw.p).norm(), 1e-15);
      // J_centre = translational rows of the frame Jacobian.
      Eigen::MatrixXd J(6, m.nv());
      frameJacobian(m, d, wc.frame, J);
      EXPECT_LT((wc.J_centre - J.topRows<3>()).cwiseAbs().maxCoeff(), 1e-15);
      // Contact point velocity = centre velocity - r w x z.
      const Eigen::Vector3d w = J.bottomRows<3>() * v;
      EXPECT_LT(
          (wc.J_point * v - (J.topRows<3>() * v - 0.127 * w.cross(wc.R_contact.col(2)))).norm(),
          1e-12);
      const Eigen::VectorXd fd_point =
          centralDifference(m, q, v, 1e-5, [&](const Eigen::VectorXd& qq) {
            RobotData dd(m);
            forwardKinematics(m, dd, qq, v);
            WheelContact c(m, side == 0 ? "wheel_L_Link" : "wheel_R_Link", 0.127);
            c.compute(m, dd, n);
            return Eigen::MatrixXd(c.J_point * v);
          });
      const Eigen::VectorXd fd_centre =
          centralDifference(m, q, v, 1e-5, [&](const Eigen::VectorXd& qq) {
            RobotData dd(m);
            forwardKinematics(m, dd, qq, v);
            WheelContact c(m, side == 0 ? "wheel_L_Link" : "wheel_R_Link", 0.127);
            c.compute(m, dd, n);
            return Eigen::MatrixXd(c.J_centre * v);
          });
      EXPECT_LT((wc.jdotv_point - fd_point).norm(), 1e-6 * (1.0 + fd_point.norm()))
          << wc.jdotv_point.transpose() << "\n"
          << fd_point.transpose();
      EXPECT_LT((wc.jdotv_centre - fd_centre).norm(), 1e-6 * (1.0 + fd_centre.norm()));
    }
  }
}

// Upright robot on flat ground rolling straight: the contact point is straight below the wheel
// centre and, when the wheel spins at v_x / r, the contact point does not slip.
TEST(RbdModel, RollingWithoutSlipHasZeroContactVelocity) {
  const RobotModel& m = tron1();
  RobotData d(m);
  Eigen::VectorXd q = m.neutralConfiguration();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv());
  const double vx = 0.7;
  v(0) = vx;
  v(6 + 3) = vx / 0.127;  // wheel_L, axis +y: +spin = forward rolling (docs/tron1.md sec. 1.2)
  v(6 + 7) = vx / 0.127;
  forwardKinematics(m, d, q, v);
  for (const char* w : {"wheel_L_Link", "wheel_R_Link"}) {
    WheelContact wc(m, w, 0.127);
    wc.compute(m, d, Eigen::Vector3d::UnitZ());
    EXPECT_LT((wc.point_W - (wc.centre_W - Eigen::Vector3d(0, 0, 0.127))).norm(), 1e-15);
    EXPECT_LT((wc.J_point * v).norm(), 1e-12) << w;
    EXPECT_NEAR((wc.J_centre * v).x(), vx, 1e-12);
  }
}

TEST(RbdModel, PerTickCallsDoNotAllocate) {
  if (!pedi::test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  const RobotModel& m = tron1();
  RobotData d(m);
  WheelContact wl(m, "wheel_L_Link", 0.127), wr(m, "wheel_R_Link", 0.127);
  Eigen::MatrixXd J(6, m.nv());
  Matrix6Xd J6(6, m.nv());
  Eigen::MatrixXd Jp(3, m.nv());
  Eigen::VectorXd q = m.neutralConfiguration(), v = Eigen::VectorXd::Zero(m.nv()), q2(m.nq());
  std::mt19937 rng(3);
  test::randomState(m, rng, q, v);
  const int f = m.frameId("wheel_L_Link");
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d sink = Eigen::Vector3d::Zero();
  pedi::test::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) {
    update(m, d, q, v);
    forwardKinematics(m, d, q, v);
    crba(m, d);
    nonLinearEffects(m, d);
    frameJacobian(m, d, f, J);
    frameJacobian(m, d, f, J6);
    pointJacobian(m, d, 3, sink, Jp);
    sink += framePlacement(m, d, f).p + frameVelocity(m, d, f).head<3>() +
            frameClassicalAcceleration(m, d, f).head<3>() +
            pointClassicalAcceleration(m, d, 2, sink);
    wl.compute(m, d, n);
    wr.compute(m, d, n);
    m.integrate(q, v, 1e-3, q2);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(sink.allFinite());
}

// ---- malformed URDFs -------------------------------------------------------------------------

std::string twoLink(const std::string& child_inertial, const std::string& joint_type = "revolute",
                    const std::string& extra = "") {
  return "<robot name=\"bad\">\n"
         "  <link name=\"base\"><inertial><mass value=\"1\"/>"
         "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" "
         "izz=\"0.1\"/></inertial></link>\n"
         "  <link name=\"arm\">" +
         child_inertial +
         "</link>\n"
         "  <joint name=\"shoulder\" type=\"" +
         joint_type +
         "\"><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 0 1\"/>"
         "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n" +
         extra + "</robot>\n";
}

std::string inertialXml(double m, double ixx, double iyy, double izz, double ixy = 0.0) {
  return "<inertial><mass value=\"" + test::num(m) + "\"/><inertia ixx=\"" + test::num(ixx) +
         "\" ixy=\"" + test::num(ixy) + "\" ixz=\"0\" iyy=\"" + test::num(iyy) +
         "\" iyz=\"0\" izz=\"" + test::num(izz) + "\"/></inertial>";
}

void expectInvalid(const std::string& xml, const std::vector<std::string>& must_contain) {
  try {
    (void)RobotModel::fromUrdfString(xml);
    ADD_FAILURE() << "no exception for:\n" << xml;
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    for (const auto& s : must_contain)
      EXPECT_NE(msg.find(s), std::string::npos) << "message '" << msg << "' lacks '" << s << "'";
  }
}

TEST(RbdMalformedUrdf, WellFormedBaselineLoads) {
  const RobotModel m = RobotModel::fromUrdfString(twoLink(inertialXml(1, 0.1, 0.1, 0.1)));
  EXPECT_EQ(m.nv(), 7);
}

TEST(RbdMalformedUrdf, MissingInertialOnMovingLink) {
  expectInvalid(twoLink(""), {"arm", "inertial"});
}

TEST(RbdMalformedUrdf, ZeroMassOnMovingLink) {
  expectInvalid(twoLink(inertialXml(0.0, 0.1, 0.1, 0.1)), {"arm", "<mass> value is 0"});
}

TEST(RbdMalformedUrdf, NegativeMass) {
  expectInvalid(twoLink(inertialXml(-1.0, 0.1, 0.1, 0.1)), {"arm", "mass"});
}

TEST(RbdMalformedUrdf, NonPhysicalInertia) {
  expectInvalid(twoLink(inertialXml(1.0, 0.1, 0.1, 0.5)), {"arm", "triangle"});
  expectInvalid(twoLink(inertialXml(1.0, -0.1, 0.1, 0.1)), {"arm", "inertia"});
  expectInvalid(twoLink(inertialXml(1.0, 0.1, 0.1, 0.1, 0.5)), {"arm", "inertia"});
}

TEST(RbdMalformedUrdf, UnknownJointType) {
  expectInvalid(twoLink(inertialXml(1, 0.1, 0.1, 0.1), "hinge"), {"shoulder", "hinge"});
}

TEST(RbdMalformedUrdf, UnsupportedJointTypes) {
  expectInvalid(twoLink(inertialXml(1, 0.1, 0.1, 0.1), "floating"), {"shoulder", "floating"});
  expectInvalid(twoLink(inertialXml(1, 0.1, 0.1, 0.1), "planar"), {"shoulder", "planar"});
}

TEST(RbdMalformedUrdf, LinkWithTwoParentsIsALoop) {
  const std::string extra =
      "  <link name=\"other\">" + inertialXml(1, 0.1, 0.1, 0.1) +
      "</link>\n"
      "  <joint name=\"j2\" type=\"revolute\"><parent link=\"base\"/><child link=\"other\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "  <joint name=\"j3\" type=\"revolute\"><parent link=\"other\"/><child link=\"arm\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
      "velocity=\"1\"/></joint>\n";
  expectInvalid(twoLink(inertialXml(1, 0.1, 0.1, 0.1), "revolute", extra), {"arm"});
}

TEST(RbdMalformedUrdf, MultipleRoots) {
  const std::string extra =
      "  <link name=\"island\">" + inertialXml(1, 0.1, 0.1, 0.1) + "</link>\n";
  expectInvalid(twoLink(inertialXml(1, 0.1, 0.1, 0.1), "revolute", extra), {"root", "island"});
}

TEST(RbdMalformedUrdf, ZeroAxisAndBadLimits) {
  std::string xml = twoLink(inertialXml(1, 0.1, 0.1, 0.1));
  xml.replace(xml.find("0 0 1"), 5, "0 0 0");
  expectInvalid(xml, {"shoulder", "axis"});
  std::string lim = twoLink(inertialXml(1, 0.1, 0.1, 0.1));
  lim.replace(lim.find("lower=\"-1\" upper=\"1\""), 20, "lower=\"1\" upper=\"-1\"");
  expectInvalid(lim, {"shoulder", "lower"});
}

TEST(RbdMalformedUrdf, NotXmlAndMissingFile) {
  expectInvalid("<robot name=\"x\"><link name=", {"URDF"});
  EXPECT_THROW((void)RobotModel::fromUrdfFile("/nonexistent/robot.urdf"), std::invalid_argument);
}

TEST(RbdMalformedUrdf, UnknownFrameAndJointNames) {
  const RobotModel& m = tron1();
  try {
    (void)m.frameId("wheel_X_Link");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wheel_X_Link"), std::string::npos);
  }
  EXPECT_THROW((void)m.jointId("nope_Joint"), std::invalid_argument);
  EXPECT_THROW((void)m.link("nope_Link"), std::invalid_argument);
  EXPECT_THROW(WheelContact(m, "nope", 0.127), std::invalid_argument);
  EXPECT_THROW(WheelContact(m, "base_Link", 0.127), std::invalid_argument);  // free flyer
  EXPECT_THROW(WheelContact(m, "wheel_L_Link", -1.0), std::invalid_argument);
  EXPECT_FALSE(m.hasFrame("nope"));
  EXPECT_TRUE(m.hasFrame("limx_imu"));
}

// ---- reduced model -----------------------------------------------------------------------------

TEST(RbdTrbParams, Tron1UrdfGivesTron1Params) {
  const TrbParams a = trbParamsFromUrdf(tron1());
  const TrbParams b = TrbParams::tron1();
  const double tol = 1e-12;
  EXPECT_NEAR(a.torso_mass_kg, b.torso_mass_kg, tol);
  EXPECT_LT((a.torso_inertia_B - b.torso_inertia_B).cwiseAbs().maxCoeff(), tol);
  EXPECT_NEAR(a.wheel_mass_kg, b.wheel_mass_kg, tol);
  EXPECT_NEAR(a.wheel_spin_inertia_kgm2, b.wheel_spin_inertia_kgm2, tol);
  EXPECT_NEAR(a.wheel_radius_m, b.wheel_radius_m, tol);
  EXPECT_NEAR(a.gravity_mps2, b.gravity_mps2, tol);
  EXPECT_LT((a.torso_com_in_base - b.torso_com_in_base).norm(), tol);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT((a.abad_point_B[i] - b.abad_point_B[i]).norm(), tol);
    EXPECT_NEAR(a.wheel_lateral_offset_m[i], b.wheel_lateral_offset_m[i], tol);
  }
  EXPECT_NEAR(a.wheel_lateral_offset_m[0], 0.0435, 1e-12);
  EXPECT_NEAR(a.wheel_lateral_offset_m[1], -0.0435, 1e-12);
  // The lumping input itself matches the published table body by body.
  const TrbLumpingInput in = trbLumpingInput(tron1());
  const TrbLumpingInput ref = TrbParams::tron1LumpingInput();
  ASSERT_EQ(in.torso_bodies.size(), ref.torso_bodies.size());
  for (std::size_t k = 0; k < in.torso_bodies.size(); ++k) {
    EXPECT_EQ(in.torso_bodies[k].name, ref.torso_bodies[k].name);
    EXPECT_NEAR(in.torso_bodies[k].mass_kg, ref.torso_bodies[k].mass_kg, tol);
    EXPECT_LT((in.torso_bodies[k].com_base - ref.torso_bodies[k].com_base).norm(), tol);
    EXPECT_LT((in.torso_bodies[k].inertia_com_base - ref.torso_bodies[k].inertia_com_base)
                  .cwiseAbs()
                  .maxCoeff(),
              tol);
  }
}

// Another robot's URDF: change the wheel cylinder radius, the wheel mass and the abad offset
// in the text; the parameters follow (radius from the collision cylinder, spin inertia about
// the axle through the joint origin, lateral offset from the joint placements).
TEST(RbdTrbParams, FollowsTheUrdf) {
  std::ifstream f(test::tron1UrdfPath());
  std::stringstream ss;
  ss << f.rdbuf();
  std::string xml = ss.str();
  auto replaceAll = [&](const std::string& from, const std::string& to) {
    int n = 0;
    for (std::size_t p = xml.find(from); p != std::string::npos;
         p = xml.find(from, p + to.size())) {
      xml.replace(p, from.size(), to);
      ++n;
    }
    return n;
  };
  ASSERT_EQ(replaceAll("radius=\"0.127\"", "radius=\"0.15\""), 2);
  ASSERT_EQ(replaceAll("<mass value=\"1.08\"/>", "<mass value=\"2.0\"/>"), 2);
  // hip joint lateral offset 0.0205 -> 0.03 (both sides): delta = 0.03 - 0.0205 + 0.0435
  ASSERT_EQ(replaceAll("xyz=\"-0.077 0.0205 0\"", "xyz=\"-0.077 0.03 0\""), 1);
  ASSERT_EQ(replaceAll("xyz=\"-0.077 -0.0205 0\"", "xyz=\"-0.077 -0.03 0\""), 1);
  const RobotModel m = RobotModel::fromUrdfString(xml);
  const TrbParams p = trbParamsFromUrdf(m);
  const TrbParams t = TrbParams::tron1();
  EXPECT_DOUBLE_EQ(p.wheel_radius_m, 0.15);
  EXPECT_NEAR(p.wheel_mass_kg, t.wheel_mass_kg + 0.92, 1e-12);
  EXPECT_NEAR(p.wheel_spin_inertia_kgm2, 0.00974272 + 2.0 * (0.00003 * 0.00003 + 0.00002 * 0.00002),
              1e-15);
  EXPECT_NEAR(p.wheel_lateral_offset_m[0], 0.03 - 0.0205 + 0.0435, 1e-12);
  EXPECT_NEAR(p.wheel_lateral_offset_m[1], -(0.03 - 0.0205 + 0.0435), 1e-12);
  EXPECT_NEAR(p.torso_mass_kg, t.torso_mass_kg, 1e-12);
}

TEST(RbdTrbParams, RadiusOverrideAndMissingLinks) {
  TrbLinkNames names;
  names.wheel_radius_m = 0.2;
  EXPECT_DOUBLE_EQ(trbParamsFromUrdf(tron1(), names).wheel_radius_m, 0.2);
  TrbLinkNames bad;
  bad.abad[1] = "abad_X_Link";
  EXPECT_THROW((void)trbParamsFromUrdf(tron1(), bad), std::invalid_argument);
}

// ---- a fixed-joint chain is merged exactly --------------------------------------------------

TEST(RbdModel, FixedJointsMergeIntoParentAndKeepFrames) {
  std::mt19937 rng(8);
  for (int k = 0; k < 20; ++k) {
    const std::string xml = test::randomUrdf(rng);
    const RobotModel m = RobotModel::fromUrdfString(xml);
    int fixed = 0;
    for (const auto& l : m.links())
      if (!l.parent_joint.empty() &&
          std::none_of(m.joints().begin(), m.joints().end(),
                       [&](const Joint& j) { return j.name == l.parent_joint; }))
        ++fixed;
    EXPECT_EQ(m.numBodies() + fixed, static_cast<int>(m.links().size()));
    EXPECT_EQ(m.frames().size(), m.links().size());
    double mass = 0.0;
    for (const auto& l : m.links()) mass += l.inertial.mass;
    EXPECT_NEAR(m.totalMass(), mass, 1e-12);
  }
}

}  // namespace
}  // namespace pedi::rbd
