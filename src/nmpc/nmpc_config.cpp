// NmpcConfig: validation and the YAML loader (keys: docs/nmpc.md, "Configuration").
#include "pedi/nmpc/nmpc_config.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/yaml_reader.hpp"
#include "pedi/model/trb_index.hpp"

namespace pedi {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw std::invalid_argument("NmpcConfig: key '" + key + "': " + what);
}
void positive(double v, const char* key) {
  if (!std::isfinite(v) || !(v > 0.0)) fail(key, "must be finite and > 0");
}
void nonNegative(double v, const char* key) {
  if (!std::isfinite(v) || !(v >= 0.0)) fail(key, "must be finite and >= 0");
}

constexpr int kIntMax = std::numeric_limits<int>::max();

// Options shared by both back ends; max_iterations, tol and time_limit_s are the NMPC's own
// (top level) and overwrite the back ends' copies, so they are refused inside a section.
template <class Options>
void commonSolverKeys(YamlKeyTable<Options>& t) {
  t.number("mu_init", &Options::mu_init);
  t.number("mu_init_warm", &Options::mu_init_warm);
  t.boolean("exact_hessian", &Options::exact_hessian);
  for (const char* k : {"max_iterations", "tol", "time_limit_s"}) {
    t.refuse(k, "set it at the top level of the NMPC config (it applies to both back ends)");
  }
}

YamlKeyTable<ocp::RiccatiIpmOptions> riccatiKeys() {
  using O = ocp::RiccatiIpmOptions;
  YamlKeyTable<O> t;
  commonSolverKeys(t);
  t.choice<O::Barrier>("barrier", &O::barrier,
                       {{"monotone", O::Barrier::Monotone}, {"adaptive", O::Barrier::Adaptive}});
  t.number("mu_min", &O::mu_min);
  t.number("kappa_mu", &O::kappa_mu);
  t.number("theta_mu", &O::theta_mu);
  t.number("kappa_eps", &O::kappa_eps);
  t.number("tau_min", &O::tau_min);
  t.number("slack_push", &O::slack_push);
  t.number("slack_push_warm", &O::slack_push_warm);
  t.number("mu_rti", &O::mu_rti);
  t.boolean("warm_barrier_from_complementarity", &O::warm_barrier_from_complementarity);
  t.boolean("rti_exact_hessian", &O::rti_exact_hessian);
  t.number("chord_tol_factor", &O::chord_tol_factor);
  t.boolean("reuse_shifted_curvature", &O::reuse_shifted_curvature);
  t.number("sparse_dynamics_density", &O::sparse_dynamics_density);
  t.number("bound_relax", &O::bound_relax);
  t.number("pivot_tol", &O::pivot_tol);
  t.integer("num_threads", &O::num_threads, 1, kIntMax);
  t.integer("max_line_search_failures", &O::max_line_search_failures, 0, kIntMax);
  t.integer("print_level", &O::print_level, 0, kIntMax);
  return t;
}

YamlKeyTable<ocp::IpoptOcpOptions> ipoptKeys() {
  using O = ocp::IpoptOcpOptions;
  YamlKeyTable<O> t;
  commonSolverKeys(t);
  t.integer("print_level", &O::print_level, 0, 12);
  t.string("linear_solver", &O::linear_solver);
  t.number("bound_relax_factor", &O::bound_relax_factor);
  t.number("warm_start_bound_push", &O::warm_start_bound_push);
  t.number("warm_start_mult_bound_push", &O::warm_start_mult_bound_push);
  t.boolean("exploit_sparsity", &O::exploit_sparsity);
  return t;
}

YamlKeyTable<NmpcWeights> weightKeys() {
  using W = NmpcWeights;
  const std::pair<const char*, double W::*> scalars[] = {
      {"torso_pos_xy", &W::torso_pos_xy},
      {"torso_pos_z", &W::torso_pos_z},
      {"torso_roll_pitch", &W::torso_roll_pitch},
      {"torso_yaw", &W::torso_yaw},
      {"wheel_pos_xy", &W::wheel_pos_xy},
      {"wheel_pos_z", &W::wheel_pos_z},
      {"wheel_angle", &W::wheel_angle},
      {"torso_vel_xy", &W::torso_vel_xy},
      {"torso_vel_z", &W::torso_vel_z},
      {"torso_rate_roll_pitch", &W::torso_rate_roll_pitch},
      {"torso_rate_yaw", &W::torso_rate_yaw},
      {"wheel_vel", &W::wheel_vel},
      {"wheel_spin_rate", &W::wheel_spin_rate},
      {"object_pos", &W::object_pos},
      {"object_vel", &W::object_vel},
      {"leg_force", &W::leg_force},
      {"wheel_torque", &W::wheel_torque},
      {"grf", &W::grf},
      {"object_force", &W::object_force},
  };
  YamlKeyTable<W> t;
  for (const auto& [key, member] : scalars) t.number(key, member);
  t.vector("Q_diag", &W::Q_diag);
  t.vector("R_diag", &W::R_diag);
  return t;
}

YamlKeyTable<NmpcLimits> limitKeys() {
  using L = NmpcLimits;
  const std::pair<const char*, double L::*> scalars[] = {
      {"leg_force_max", &L::leg_force_max},         {"wheel_torque_max", &L::wheel_torque_max},
      {"lambda_z_max", &L::lambda_z_max},           {"mu_wheel_ground", &L::mu_wheel_ground},
      {"mu_wheel_object", &L::mu_wheel_object},     {"mu_object_ground", &L::mu_object_ground},
      {"swing_clearance", &L::swing_clearance},     {"ground_height", &L::ground_height},
      {"object_top_height", &L::object_top_height},
  };
  YamlKeyTable<L> t;
  for (const auto& [key, member] : scalars) t.number(key, member);
  t.boolean("friction_pyramid_inscribed", &L::friction_pyramid_inscribed);
  t.integer("swing_ramp_stages", &L::swing_ramp_stages, 1, kIntMax);
  return t;
}

YamlKeyTable<NmpcConfig> configKeys() {
  using C = NmpcConfig;
  YamlKeyTable<C> t;
  t.choice<NmpcModel>("model", &C::model, {{"trb", NmpcModel::Trb}, {"trbo1d", NmpcModel::Trbo1d}});
  t.integer("horizon", &C::horizon, 2, NmpcConfig::kMaxHorizon);
  t.number("dt", &C::dt);
  t.section("weights", &C::weights, weightKeys());
  t.section("limits", &C::limits, limitKeys());
  t.number("dare_discount", &C::dare_discount);
  t.number("terminal_scale", &C::terminal_scale);
  t.choice<ocp::SolverBackend>(
      "backend", &C::backend,
      {{"riccati_ipm", ocp::SolverBackend::RiccatiIpm}, {"ipopt", ocp::SolverBackend::Ipopt}});
  t.choice<NmpcWarmStart>("warm_start", &C::warm_start,
                          {{"shift", NmpcWarmStart::Shift},
                           {"keep", NmpcWarmStart::Keep},
                           {"cold", NmpcWarmStart::Cold}});
  t.integer("max_iterations", &C::max_iterations, 1, kIntMax);
  t.number("tol", &C::tol);
  t.number("time_limit_s", &C::time_limit_s);
  t.number("accept_primal_residual", &C::accept_primal_residual);
  t.section("riccati", &C::riccati, riccatiKeys());
  t.section("ipopt", &C::ipopt, ipoptKeys());
  return t;
}

// The back ends' options with the NMPC's own max_iterations, tol and time limit, as the Nmpc
// constructor passes them.
template <class Options>
void checkSolverOptions(Options o, const NmpcConfig& c, const std::string& section) {
  o.max_iterations = c.max_iterations;
  o.tol = c.tol;
  o.time_limit_s = c.time_limit_s;
  const ocp::OptionCheck r = o.check();
  if (!r.ok()) fail(section + "." + r.field, r.what);
}

}  // namespace

void NmpcConfig::validate() const {
  if (model != NmpcModel::Trb && model != NmpcModel::Trbo1d) fail("model", "must be trb or trbo1d");
  if (backend != ocp::SolverBackend::RiccatiIpm && backend != ocp::SolverBackend::Ipopt)
    fail("backend", "must be riccati_ipm or ipopt");
  if (warm_start != NmpcWarmStart::Shift && warm_start != NmpcWarmStart::Keep &&
      warm_start != NmpcWarmStart::Cold)
    fail("warm_start", "must be shift, keep or cold");
  if (horizon < 2 || horizon > kMaxHorizon)
    fail("horizon", "must be in [2, " + std::to_string(kMaxHorizon) + "]");
  positive(dt, "dt");
  if (!(dare_discount > 0.0 && dare_discount <= 1.0)) fail("dare_discount", "must be in (0, 1]");
  nonNegative(terminal_scale, "terminal_scale");
  if (max_iterations < 1) fail("max_iterations", "must be >= 1");
  positive(tol, "tol");
  positive(time_limit_s, "time_limit_s");
  positive(accept_primal_residual, "accept_primal_residual");

  const NmpcLimits& L = limits;
  positive(L.leg_force_max, "limits.leg_force_max");
  positive(L.wheel_torque_max, "limits.wheel_torque_max");
  positive(L.lambda_z_max, "limits.lambda_z_max");
  positive(L.mu_wheel_ground, "limits.mu_wheel_ground");
  positive(L.mu_wheel_object, "limits.mu_wheel_object");
  nonNegative(L.mu_object_ground, "limits.mu_object_ground");
  nonNegative(L.swing_clearance, "limits.swing_clearance");
  if (L.swing_ramp_stages < 1) fail("limits.swing_ramp_stages", "must be >= 1");
  if (!std::isfinite(L.ground_height)) fail("limits.ground_height", "must be finite");
  if (!std::isfinite(L.object_top_height)) fail("limits.object_top_height", "must be finite");

  const NmpcWeights& w = weights;
  const bool trbo = model == NmpcModel::Trbo1d;
  const int nx = trbo ? trbo1d::kNx : trb::kNx;
  const int nu = trbo ? trbo1d::kNu : trb::kNu;
  const std::string model_name = trbo ? "trbo1d" : "trb";
  if (w.Q_diag.size() != 0 && w.Q_diag.size() != nx) {
    fail("weights.Q_diag", "expected nx = " + std::to_string(nx) + " values for model " +
                               model_name + ", got " + std::to_string(w.Q_diag.size()));
  }
  if (!w.Q_diag.allFinite() || (w.Q_diag.array() < 0.0).any()) {
    fail("weights.Q_diag", "must be finite and >= 0");
  }
  if (w.R_diag.size() != 0 && w.R_diag.size() != nu) {
    fail("weights.R_diag", "expected nu = " + std::to_string(nu) + " values for model " +
                               model_name + ", got " + std::to_string(w.R_diag.size()));
  }
  if (!w.R_diag.allFinite() || !(w.R_diag.array() > 0.0).all()) {
    fail("weights.R_diag", "must be finite and > 0");
  }
  const std::pair<const char*, double> state_weights[] = {
      {"weights.torso_pos_xy", w.torso_pos_xy},
      {"weights.torso_pos_z", w.torso_pos_z},
      {"weights.torso_roll_pitch", w.torso_roll_pitch},
      {"weights.torso_yaw", w.torso_yaw},
      {"weights.wheel_pos_xy", w.wheel_pos_xy},
      {"weights.wheel_pos_z", w.wheel_pos_z},
      {"weights.wheel_angle", w.wheel_angle},
      {"weights.torso_vel_xy", w.torso_vel_xy},
      {"weights.torso_vel_z", w.torso_vel_z},
      {"weights.torso_rate_roll_pitch", w.torso_rate_roll_pitch},
      {"weights.torso_rate_yaw", w.torso_rate_yaw},
      {"weights.wheel_vel", w.wheel_vel},
      {"weights.wheel_spin_rate", w.wheel_spin_rate},
      {"weights.object_pos", w.object_pos},
      {"weights.object_vel", w.object_vel},
  };
  for (const auto& [key, v] : state_weights) nonNegative(v, key);
  const std::pair<const char*, double> input_weights[] = {
      {"weights.leg_force", w.leg_force},
      {"weights.wheel_torque", w.wheel_torque},
      {"weights.grf", w.grf},
      {"weights.object_force", w.object_force},
  };
  for (const auto& [key, v] : input_weights) positive(v, key);

  checkSolverOptions(riccati, *this, "riccati");
  checkSolverOptions(ipopt, *this, "ipopt");
}

NmpcConfig NmpcConfig::fromYamlString(const std::string& yaml) {
  const YamlReader reader("NmpcConfig");
  NmpcConfig c;
  configKeys().apply(reader, c, reader.loadDocument(yaml, "nmpc"));
  c.validate();
  return c;
}

NmpcConfig NmpcConfig::fromYamlFile(const std::string& path) {
  const YamlReader reader("NmpcConfig");
  const std::string text = reader.readFile(path);
  try {
    return fromYamlString(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + " (in " + path + ")");
  }
}

}  // namespace pedi
