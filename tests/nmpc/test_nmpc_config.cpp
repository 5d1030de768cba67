// NmpcConfig from YAML: the keys of docs/nmpc.md set their members, untouched keys keep the
// defaults, and every kind of bad input throws std::invalid_argument naming the key.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "pedi/model/trb_index.hpp"
#include "pedi/nmpc/nmpc.hpp"

namespace pedi {
namespace {

TEST(NmpcConfigYaml, LoadsEverySection) {
  const NmpcConfig def;
  const NmpcConfig c = NmpcConfig::fromYamlString(R"(
nmpc:
  model: trbo1d
  horizon: 30
  dt: 0.025
  backend: ipopt
  warm_start: keep
  max_iterations: 40
  tol: 1.0e-7
  time_limit_s: 0.5
  accept_primal_residual: 1.0e-3
  dare_discount: 0.98
  terminal_scale: 2.0
  weights:
    torso_pos_xy: 30
    grf: 1.0e-3
    R_diag: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
  limits:
    mu_wheel_ground: 0.6
    friction_pyramid_inscribed: false
    swing_ramp_stages: 4
  riccati:
    barrier: adaptive
    num_threads: 2
    chord_tol_factor: 0
    exact_hessian: false
  ipopt:
    linear_solver: mumps
    print_level: 3
)");
  EXPECT_EQ(c.model, NmpcModel::Trbo1d);
  EXPECT_EQ(c.horizon, 30);
  EXPECT_DOUBLE_EQ(c.dt, 0.025);
  EXPECT_EQ(c.backend, ocp::SolverBackend::Ipopt);
  EXPECT_EQ(c.warm_start, NmpcWarmStart::Keep);
  EXPECT_EQ(c.max_iterations, 40);
  EXPECT_DOUBLE_EQ(c.tol, 1e-7);
  EXPECT_DOUBLE_EQ(c.time_limit_s, 0.5);
  EXPECT_DOUBLE_EQ(c.accept_primal_residual, 1e-3);
  EXPECT_DOUBLE_EQ(c.dare_discount, 0.98);
  EXPECT_DOUBLE_EQ(c.terminal_scale, 2.0);
  EXPECT_DOUBLE_EQ(c.weights.torso_pos_xy, 30.0);
  EXPECT_DOUBLE_EQ(c.weights.grf, 1e-3);
  EXPECT_EQ(c.weights.R_diag.size(), trbo1d::kNu);
  EXPECT_DOUBLE_EQ(c.limits.mu_wheel_ground, 0.6);
  EXPECT_FALSE(c.limits.friction_pyramid_inscribed);
  EXPECT_EQ(c.limits.swing_ramp_stages, 4);
  EXPECT_EQ(c.riccati.barrier, ocp::RiccatiIpmOptions::Barrier::Adaptive);
  EXPECT_EQ(c.riccati.num_threads, 2);
  EXPECT_DOUBLE_EQ(c.riccati.chord_tol_factor, 0.0);
  EXPECT_FALSE(c.riccati.exact_hessian);
  EXPECT_EQ(c.ipopt.linear_solver, "mumps");
  EXPECT_EQ(c.ipopt.print_level, 3);
  // Untouched keys keep the defaults.
  EXPECT_DOUBLE_EQ(c.weights.torso_pos_z, def.weights.torso_pos_z);
  EXPECT_DOUBLE_EQ(c.limits.lambda_z_max, def.limits.lambda_z_max);
  EXPECT_DOUBLE_EQ(c.riccati.mu_rti, def.riccati.mu_rti);
  EXPECT_EQ(c.weights.Q_diag.size(), 0);
  // Keys at the top level, without the `nmpc:` section; an empty document gives the defaults.
  EXPECT_EQ(NmpcConfig::fromYamlString("horizon: 12").horizon, 12);
  EXPECT_EQ(NmpcConfig::fromYamlString("").horizon, def.horizon);
  // The loaded config builds a working NMPC.
  const NmpcConfig small = NmpcConfig::fromYamlString("horizon: 10\nriccati: {num_threads: 1}");
  Nmpc nmpc(TrbParams::tron1(), small);
  EXPECT_EQ(nmpc.horizon(), 10);
}

TEST(NmpcConfigYaml, BadInputNamesTheKey) {
  auto expectThrowMentioning = [](const std::string& yaml, const std::string& word) {
    try {
      (void)NmpcConfig::fromYamlString(yaml);
      ADD_FAILURE() << "no exception for: " << yaml;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  // unknown keys, at the top level and in a section
  expectThrowMentioning("horizn: 10", "horizn");
  expectThrowMentioning("weights: {torso_pos: 1}", "weights.torso_pos");
  expectThrowMentioning("riccati: {chord_tol: 1}", "riccati.chord_tol");
  // wrong types
  expectThrowMentioning("dt: fast", "dt");
  expectThrowMentioning("horizon: 2.5", "horizon");
  expectThrowMentioning("weights: 3", "weights");
  expectThrowMentioning("limits: {friction_pyramid_inscribed: maybe}",
                        "friction_pyramid_inscribed");
  expectThrowMentioning("weights: {Q_diag: 1}", "weights.Q_diag");
  expectThrowMentioning("model: trbo2d", "model");
  expectThrowMentioning("backend: fatrop", "backend");
  // wrong vector lengths (nx = 28, nu = 14 for the TRB model; 30, 15 for TRBO-1D)
  expectThrowMentioning("weights: {Q_diag: [1, 2, 3]}", "weights.Q_diag");
  expectThrowMentioning("weights: {R_diag: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}",
                        "weights.R_diag");
  // out-of-range values (validate())
  expectThrowMentioning("dt: -0.01", "dt");
  expectThrowMentioning("limits: {mu_wheel_ground: 0}", "limits.mu_wheel_ground");
  expectThrowMentioning("weights: {leg_force: 0}", "weights.leg_force");
  expectThrowMentioning("horizon: 1", "horizon");
  // options the NMPC sets for both back ends are refused inside a back end's section
  expectThrowMentioning("riccati: {max_iterations: 5}", "riccati.max_iterations");
  // parse errors and missing files
  expectThrowMentioning("weights: [1, 2", "YAML");
  EXPECT_THROW((void)NmpcConfig::fromYamlFile("/nonexistent/nmpc.yaml"), std::invalid_argument);
}

TEST(NmpcConfigYaml, LoadsAFile) {
  const std::string path = ::testing::TempDir() + "/nmpc_test.yaml";
  {
    std::ofstream f(path);
    f << "nmpc:\n  horizon: 15\n  limits:\n    swing_clearance: 0.03\n";
  }
  const NmpcConfig c = NmpcConfig::fromYamlFile(path);
  EXPECT_EQ(c.horizon, 15);
  EXPECT_DOUBLE_EQ(c.limits.swing_clearance, 0.03);
  {
    std::ofstream f(path);
    f << "horizon: -3\n";
  }
  try {
    (void)NmpcConfig::fromYamlFile(path);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(NmpcConfig, ValidateNamesTheField) {
  NmpcConfig c;
  c.limits.swing_ramp_stages = 0;
  try {
    c.validate();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("limits.swing_ramp_stages"), std::string::npos)
        << e.what();
  }
  NmpcConfig q;
  q.weights.Q_diag = Eigen::VectorXd::Ones(5);
  EXPECT_THROW(q.validate(), std::invalid_argument);
  EXPECT_THROW(Nmpc(TrbParams::tron1(), q), std::invalid_argument);
}

}  // namespace
}  // namespace pedi
