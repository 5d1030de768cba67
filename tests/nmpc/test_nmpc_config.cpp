// NmpcConfig from YAML: the keys of docs/nmpc.md set their members, untouched keys keep the
// defaults, and every kind of bad input throws std::invalid_argument naming the key.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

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

// What a careless or hostile config file does: every case throws std::invalid_argument (never
// a yaml-cpp exception type) naming the key.
TEST(NmpcConfigYaml, MalformedFilesNameTheKey) {
  auto expectThrowMentioning = [](const std::string& yaml, const std::string& word) {
    try {
      (void)NmpcConfig::fromYamlString(yaml);
      ADD_FAILURE() << "no exception for: " << yaml;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not std::invalid_argument for: " << yaml << ": " << e.what();
    }
  };
  // duplicate keys (yaml-cpp keeps both; the last one used to win)
  expectThrowMentioning("horizon: 10\nhorizon: 20", "'horizon': duplicate key (line 2)");
  expectThrowMentioning("weights: {grf: 1, grf: 2}", "weights.grf': duplicate key");
  expectThrowMentioning("nmpc: {dt: 0.01}\nnmpc: {dt: 0.02}", "'nmpc': duplicate key");
  // a key that is a list or a map (used to throw YAML::TypedBadConversion)
  expectThrowMentioning("? [a, b]\n: 1", "a key is a list or map");
  expectThrowMentioning("limits: {? {a: 1} : 2}", "limits");
  // a list or map where a number, a name or a section is expected
  expectThrowMentioning("tol: [1, 2]", "'tol': expected a number");
  expectThrowMentioning("model: {trb: 1}", "'model': expected a string");
  expectThrowMentioning("limits: [1, 2]", "'limits': expected a map");
  // numbers that are not finite or out of range
  expectThrowMentioning("tol: .inf", "'tol'");
  expectThrowMentioning("tol: .nan", "'tol'");
  expectThrowMentioning("limits: {ground_height: .nan}", "limits.ground_height");
  expectThrowMentioning("limits: {ground_height: .inf}", "limits.ground_height");
  expectThrowMentioning("horizon: 100000", "'horizon'");
  expectThrowMentioning("horizon: 1e300", "'horizon'");
  expectThrowMentioning("riccati: {mu_min: -1}", "riccati.mu_min");
  expectThrowMentioning("riccati: {kappa_mu: 2}", "riccati.kappa_mu");
  expectThrowMentioning("riccati: {pivot_tol: .nan}", "riccati.pivot_tol");
  expectThrowMentioning("ipopt: {warm_start_bound_push: 0}", "ipopt.warm_start_bound_push");
  expectThrowMentioning("ipopt: {linear_solver: ''}", "ipopt.linear_solver");
}

TEST(NmpcConfig, ValidateChecksEnumsHorizonAndSolverOptions) {
  auto expectThrowMentioning = [](const NmpcConfig& c, const std::string& word) {
    try {
      c.validate();
      ADD_FAILURE() << "no exception, expected one naming " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  NmpcConfig c;
  c.tol = inf;
  expectThrowMentioning(c, "'tol'");
  c = NmpcConfig{};
  c.limits.ground_height = nan;
  expectThrowMentioning(c, "limits.ground_height");
  c = NmpcConfig{};
  c.model = static_cast<NmpcModel>(5);
  expectThrowMentioning(c, "'model'");
  c = NmpcConfig{};
  c.backend = static_cast<ocp::SolverBackend>(-1);
  expectThrowMentioning(c, "'backend'");
  c = NmpcConfig{};
  c.warm_start = static_cast<NmpcWarmStart>(3);
  expectThrowMentioning(c, "'warm_start'");
  c = NmpcConfig{};
  c.riccati.barrier = static_cast<ocp::RiccatiIpmOptions::Barrier>(9);
  expectThrowMentioning(c, "riccati.barrier");
  c = NmpcConfig{};
  c.riccati.num_threads = 0;
  expectThrowMentioning(c, "riccati.num_threads");
  c = NmpcConfig{};
  c.ipopt.print_level = 99;
  expectThrowMentioning(c, "ipopt.print_level");
  // The NMPC's own tol / max_iterations / time limit are what the back ends get: their copies in
  // the sections are not checked.
  c = NmpcConfig{};
  c.riccati.tol = nan;
  EXPECT_NO_THROW(c.validate());
  // A horizon of 1e5 is refused before anything is allocated (it used to run for 30 s into
  // std::bad_alloc).
  c = NmpcConfig{};
  c.horizon = 100000;
  expectThrowMentioning(c, "'horizon'");
  EXPECT_THROW(Nmpc(TrbParams::tron1(), c), std::invalid_argument);
  c.horizon = NmpcConfig::kMaxHorizon;
  EXPECT_NO_THROW(c.validate());
}

// Every TrbParams field is checked; a NaN stance wheel centre used to flow into the stance
// state, the references and the fallback trajectory.
TEST(TrbParamsValidate, EveryFieldIsChecked) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::pair<const char*, void (*)(TrbParams&, double)> cases[] = {
      {"torso_mass_kg", [](TrbParams& p, double v) { p.torso_mass_kg = v; }},
      {"wheel_mass_kg", [](TrbParams& p, double v) { p.wheel_mass_kg = v; }},
      {"wheel_spin_inertia_kgm2", [](TrbParams& p, double v) { p.wheel_spin_inertia_kgm2 = v; }},
      {"wheel_radius_m", [](TrbParams& p, double v) { p.wheel_radius_m = v; }},
      {"gravity_mps2", [](TrbParams& p, double v) { p.gravity_mps2 = v; }},
      {"object_mass_kg", [](TrbParams& p, double v) { p.object_mass_kg = v; }},
      {"torso_inertia_B", [](TrbParams& p, double v) { p.torso_inertia_B(1, 2) = v; }},
      {"hip geometry of leg 1", [](TrbParams& p, double v) { p.abad_point_B[1].y() = v; }},
      {"hip geometry of leg 0", [](TrbParams& p, double v) { p.wheel_lateral_offset_m[0] = v; }},
      {"wheel_centre_stance_B[0]",
       [](TrbParams& p, double v) { p.wheel_centre_stance_B[0].z() = v; }},
      {"wheel_centre_stance_B[1]",
       [](TrbParams& p, double v) { p.wheel_centre_stance_B[1].x() = v; }},
      {"torso_com_in_base", [](TrbParams& p, double v) { p.torso_com_in_base.x() = v; }},
      {"terrain_normal_W", [](TrbParams& p, double v) { p.terrain_normal_W.x() = v; }},
      {"object_axis_W", [](TrbParams& p, double v) { p.object_axis_W.z() = v; }},
  };
  for (const auto& [field, set] : cases) {
    for (const double v : {nan, inf}) {
      TrbParams p = TrbParams::tron1();
      set(p, v);
      try {
        p.validate();
        ADD_FAILURE() << field << " = " << v << " accepted";
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      }
      EXPECT_THROW(Nmpc(p, NmpcConfig{}), std::invalid_argument) << field;
    }
  }
  EXPECT_NO_THROW(TrbParams::tron1().validate());
}

}  // namespace
}  // namespace pedi
