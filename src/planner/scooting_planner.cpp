// Ipopt back end of the scooting planner (see pedi/planner/scooting_planner.hpp).
#include "pedi/planner/scooting_planner.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

#include "pedi/model/trb_index.hpp"
#include "pedi/planner/scooting_transcription.hpp"

namespace pedi {

namespace {
using Ipopt::Index;
using Ipopt::Number;
constexpr double kIpoptInf = 2e19;

double clampInf(double v) { return std::isfinite(v) ? v : (v > 0 ? kIpoptInf : -kIpoptInf); }

class ScootingTnlp : public Ipopt::TNLP {
 public:
  ScootingTnlp(const ScootingTranscription& tr, const Eigen::VectorXd& z0,
               const ScootingPlan* duals)
      : tr_(tr), z0_(z0), duals_(duals) {}

  Eigen::VectorXd z, z_lower, z_upper, lambda;
  double obj = 0.0;
  Ipopt::SolverReturn ret = Ipopt::INTERNAL_ERROR;
  int iterations = 0;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = tr_.numVariables();
    m = tr_.numConstraints();
    nnz_jac = tr_.numJacobianNonZeros();
    nnz_h = tr_.numHessianNonZeros();
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = clampInf(tr_.lowerBounds()[i]);
      xu[i] = clampInf(tr_.upperBounds()[i]);
    }
    for (Index i = 0; i < m; ++i) {
      gl[i] = clampInf(tr_.constraintLower()[i]);
      gu[i] = clampInf(tr_.constraintUpper()[i]);
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* zl, Number* zu,
                          Index m, bool init_lambda, Number* lam) override {
    if ((init_z || init_lambda) && duals_ == nullptr) return false;
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = z0_[i];
    if (init_z)
      for (Index i = 0; i < n; ++i) {
        zl[i] = duals_->bound_multipliers_lower[i];
        zu[i] = duals_->bound_multipliers_upper[i];
      }
    if (init_lambda)
      for (Index i = 0; i < m; ++i) lam[i] = duals_->constraint_multipliers[i];
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = tr_.cost(x);
    return std::isfinite(f);
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    tr_.costGradient(x, g);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    tr_.constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < nele; ++i) {
        iRow[i] = tr_.jacobianRows()[i];
        jCol[i] = tr_.jacobianCols()[i];
      }
    } else {
      tr_.jacobianValues(x, values);
    }
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool,
              Index nele, Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < nele; ++i) {
        iRow[i] = tr_.hessianRows()[i];
        jCol[i] = tr_.hessianCols()[i];
      }
    } else {
      tr_.hessianValues(x, sigma, lambda, values);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* zl,
                         const Number* zu, Index m, const Number*, const Number* lam,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    ret = status;
    z = Eigen::Map<const Eigen::VectorXd>(x, n);
    z_lower = Eigen::Map<const Eigen::VectorXd>(zl, n);
    z_upper = Eigen::Map<const Eigen::VectorXd>(zu, n);
    lambda = Eigen::Map<const Eigen::VectorXd>(lam, m);
    obj = obj_value;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations = iter;
    return true;
  }

 private:
  const ScootingTranscription& tr_;
  Eigen::VectorXd z0_;
  const ScootingPlan* duals_;  ///< the warm start's multipliers (nullptr: primal only)
};

bool finite(double v) { return std::isfinite(v); }

void fillPlan(const ScootingTranscription& tr, const Eigen::VectorXd& z, ScootingPlan& plan) {
  const int N = tr.N();
  plan.t.resize(N + 1);
  plan.x.resize(14, N + 1);
  plan.u.resize(6, N);
  double t = 0.0;
  for (int k = 0; k <= N; ++k) {
    plan.t[k] = t;
    plan.x.col(k) = z.segment<14>(tr.stateIndex(k));
    if (k < N) {
      plan.u.col(k) = z.segment<6>(tr.inputIndex(k));
      t += tr.dt(k);
    }
  }
  plan.slip = tr.slip();
  plan.on_object = tr.onObject();
  plan.displacement_m = plan.x(sagittal::kObjectX, N) - plan.x(sagittal::kObjectX, 0);
  plan.cost = tr.cost(z.data());
  plan.max_violation = tr.maxViolation(z.data());
}
}  // namespace

std::string ScootingPlanner::validate(const ScootingProblem& pr) {
  if (pr.phases.empty()) return "no phases";
  for (size_t i = 0; i < pr.phases.size(); ++i) {
    const ScootingPhase& ph = pr.phases[i];
    if (!finite(ph.duration_s) || ph.duration_s <= 0.0)
      return "phase " + std::to_string(i) + ": duration must be positive and finite";
    if (ph.intervals < 1) return "phase " + std::to_string(i) + ": needs at least one interval";
    if (ph.slip_direction != 1 && ph.slip_direction != -1)
      return "phase " + std::to_string(i) + ": slip_direction must be +1 or -1";
  }
  if (pr.numIntervals() > 100000) return "too many intervals";
  try {
    pr.params.validate();
  } catch (const std::exception& e) {
    return std::string("params: ") + e.what();
  }
  if (!finite(pr.params.object_mass_kg) || pr.params.object_mass_kg <= 0.0)
    return "object mass must be positive and finite";
  if (!pr.x_init.allFinite()) return "x_init is not finite";
  if (pr.boundary == ScootingBoundary::Periodic && pr.x_init.tail<7>().norm() != 0.0)
    return "a periodic cycle starts at rest: x_init rates must be zero";
  const ScootingLimits& L = pr.limits;
  for (double v :
       {L.leg_force_max, L.wheel_torque_max, L.lambda_z_max, L.mu_wheel_object, L.pitch_max,
        L.torso_height_max, L.torso_offset_max, L.torso_speed_max, L.object_speed_max})
    if (!finite(v) || v <= 0.0) return "limits must be positive and finite";
  for (double v : {L.lambda_z_min, L.mu_object_ground, L.torso_height_min})
    if (!finite(v) || v < 0.0) return "limits must be non-negative and finite";
  if (L.lambda_z_min > L.lambda_z_max) return "lambda_z_min > lambda_z_max";
  if (L.torso_height_min > L.torso_height_max) return "torso_height_min > torso_height_max";
  const ScootingWeights& w = pr.weights;
  for (double v : {w.displacement, w.leg_force, w.wheel_torque, w.grf, w.object_force, w.input_rate,
                   w.pitch_rate})
    if (!finite(v) || v < 0.0) return "weights must be non-negative and finite";
  if (!finite(pr.target_displacement_m)) return "target displacement is not finite";
  return {};
}

ScootingPlan ScootingPlanner::plan(const ScootingProblem& problem,
                                   const ScootingPlan* warm_start) const {
  const auto t0 = std::chrono::steady_clock::now();
  ScootingPlan plan;
  const std::string why = validate(problem);
  if (!why.empty()) {
    plan.status = PlannerStatus::InvalidInput;
    plan.message = "invalid input: " + why;
    return plan;
  }
  // A certificate of infeasibility that needs no solve: a slip phase entered from rest needs
  // -d lambda_x >= mu_o (lambda_z + m_o g) in its first interval, and the wheel-object cone
  // |lambda_x| <= mu_w lambda_z with lambda_z <= lambda_z_max bounds what the wheel can transmit.
  {
    const ScootingLimits& L = problem.limits;
    const double need =
        L.mu_object_ground * problem.params.object_mass_kg * problem.params.gravity_mps2;
    const double can = (L.mu_wheel_object - L.mu_object_ground) * L.lambda_z_max;
    bool from_rest = problem.x_init[sagittal::kVel + sagittal::kObjectX] == 0.0;
    for (const ScootingPhase& ph : problem.phases) {
      if (ph.slip && from_rest && (!ph.on_object || can < need)) {
        char buf[240];
        std::snprintf(buf, sizeof buf,
                      "infeasible task: the board cannot start sliding: it needs (mu_wo - mu_o) "
                      "lambda_z >= mu_o m_o g = %.1f N, the limits allow at most %.1f N",
                      need, std::max(0.0, can));
        plan.status = PlannerStatus::Infeasible;
        plan.message = buf;
        return plan;
      }
      from_rest = !ph.slip;
    }
  }
  try {
    const ScootingTranscription tr(problem);
    Eigen::VectorXd z0 = tr.initialGuess();
    const ScootingPlan* duals = nullptr;
    if (warm_start != nullptr && warm_start->numIntervals() == tr.N() &&
        warm_start->x.cols() == tr.N() + 1 && warm_start->x.allFinite() &&
        warm_start->u.allFinite()) {
      if (options_.warm_start_duals &&
          warm_start->bound_multipliers_lower.size() == tr.numVariables() &&
          warm_start->bound_multipliers_upper.size() == tr.numVariables() &&
          warm_start->constraint_multipliers.size() == tr.numConstraints() &&
          warm_start->bound_multipliers_lower.allFinite() &&
          warm_start->bound_multipliers_upper.allFinite() &&
          warm_start->constraint_multipliers.allFinite())
        duals = warm_start;
      for (int k = 0; k <= tr.N(); ++k) {
        z0.segment<14>(tr.stateIndex(k)) = warm_start->x.col(k);
        if (k < tr.N()) z0.segment<6>(tr.inputIndex(k)) = warm_start->u.col(k);
      }
      z0.segment<14>(0) = problem.x_init;
    }
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->RethrowNonIpoptException(false);
    Ipopt::OptionsList& o = *app->Options();
    o.SetIntegerValue("print_level", options_.print_level);
    o.SetStringValue("sb", "yes");
    o.SetIntegerValue("max_iter", options_.max_iterations);
    o.SetNumericValue("max_cpu_time", options_.time_limit_s);
    o.SetNumericValue("tol", options_.tol);
    o.SetNumericValue("constr_viol_tol", options_.constraint_tol);
    o.SetStringValue("linear_solver", options_.linear_solver);
    o.SetStringValue("mu_strategy", "adaptive");
    o.SetStringValue("hessian_approximation", options_.exact_hessian ? "exact" : "limited-memory");
    if (duals != nullptr) {
      // A primal-dual start near the solution: start the barrier small and keep the point.
      o.SetStringValue("warm_start_init_point", "yes");
      o.SetNumericValue("mu_init", options_.warm_start_mu_init);
      o.SetNumericValue("warm_start_bound_push", 1e-6);
      o.SetNumericValue("warm_start_slack_bound_push", 1e-6);
      o.SetNumericValue("warm_start_mult_bound_push", 1e-6);
    }
    if (app->Initialize() != Ipopt::Solve_Succeeded) {
      plan.status = PlannerStatus::SolverError;
      plan.message = "Ipopt failed to initialise";
      return plan;
    }
    Ipopt::SmartPtr<ScootingTnlp> nlp = new ScootingTnlp(tr, z0, duals);
    const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
    plan.iterations = nlp->iterations;
    if (nlp->z.size() == tr.numVariables()) {
      fillPlan(tr, nlp->z, plan);
      plan.bound_multipliers_lower = nlp->z_lower;
      plan.bound_multipliers_upper = nlp->z_upper;
      plan.constraint_multipliers = nlp->lambda;
    }
    const double viol =
        nlp->z.size() ? plan.max_violation : std::numeric_limits<double>::infinity();
    const bool feasible = viol <= 10.0 * options_.constraint_tol;
    char buf[160];
    std::snprintf(buf, sizeof buf, "Ipopt status %d after %d iterations, max violation %.3g",
                  static_cast<int>(st), plan.iterations, viol);
    plan.message = buf;
    switch (st) {
      case Ipopt::Solve_Succeeded:
      case Ipopt::Solved_To_Acceptable_Level:
        plan.status = feasible ? PlannerStatus::Solved : PlannerStatus::SolverError;
        break;
      case Ipopt::Infeasible_Problem_Detected:
        plan.status = PlannerStatus::Infeasible;
        plan.message = "infeasible task (locally infeasible constraints): " + plan.message;
        break;
      case Ipopt::Restoration_Failed:
      case Ipopt::Search_Direction_Becomes_Too_Small:
        plan.status = feasible ? PlannerStatus::SolverError : PlannerStatus::Infeasible;
        if (!feasible) plan.message = "infeasible task (no feasible point found): " + plan.message;
        break;
      case Ipopt::Maximum_Iterations_Exceeded:
      case Ipopt::Maximum_CpuTime_Exceeded:
        plan.status = PlannerStatus::MaxIterations;
        if (!feasible) plan.message = "no feasible point found (target too far?): " + plan.message;
        break;
      default:
        plan.status = PlannerStatus::SolverError;
    }
  } catch (const std::exception& e) {
    plan.status = PlannerStatus::SolverError;
    plan.message = std::string("exception: ") + e.what();
  }
  plan.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return plan;
}

}  // namespace pedi
