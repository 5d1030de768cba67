// Ipopt back end of the planners (see planner/ipopt_collocation.hpp).
#include "planner/ipopt_collocation.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

namespace pedi::detail {

namespace {
using Ipopt::Index;
using Ipopt::Number;
constexpr double kIpoptInf = 2e19;

double clampInf(double v) { return std::isfinite(v) ? v : (v > 0 ? kIpoptInf : -kIpoptInf); }

class CollocationTnlp : public Ipopt::TNLP {
 public:
  CollocationTnlp(const CollocationNlp& nlp, const Eigen::VectorXd& z0, const PlanarPlan* duals)
      : nlp_(nlp), z0_(z0), duals_(duals) {}

  Eigen::VectorXd z, z_lower, z_upper, lambda;
  int iterations = 0;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = nlp_.numVariables();
    m = nlp_.numConstraints();
    nnz_jac = nlp_.numJacobianNonZeros();
    nnz_h = nlp_.numHessianNonZeros();
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = clampInf(nlp_.lowerBounds()[i]);
      xu[i] = clampInf(nlp_.upperBounds()[i]);
    }
    for (Index i = 0; i < m; ++i) {
      gl[i] = clampInf(nlp_.constraintLower()[i]);
      gu[i] = clampInf(nlp_.constraintUpper()[i]);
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
    f = nlp_.cost(x);
    return std::isfinite(f);
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    nlp_.costGradient(x, g);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    nlp_.constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < nele; ++i) {
        iRow[i] = nlp_.jacobianRows()[i];
        jCol[i] = nlp_.jacobianCols()[i];
      }
    } else {
      nlp_.jacobianValues(x, values);
    }
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool,
              Index nele, Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < nele; ++i) {
        iRow[i] = nlp_.hessianRows()[i];
        jCol[i] = nlp_.hessianCols()[i];
      }
    } else {
      nlp_.hessianValues(x, sigma, lambda, values);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* zl,
                         const Number* zu, Index m, const Number*, const Number* lam, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    z = Eigen::Map<const Eigen::VectorXd>(x, n);
    z_lower = Eigen::Map<const Eigen::VectorXd>(zl, n);
    z_upper = Eigen::Map<const Eigen::VectorXd>(zu, n);
    lambda = Eigen::Map<const Eigen::VectorXd>(lam, m);
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations = iter;
    return true;
  }

 private:
  const CollocationNlp& nlp_;
  Eigen::VectorXd z0_;
  const PlanarPlan* duals_;  ///< the warm start's multipliers (nullptr: primal only)
};
}  // namespace

CollocationSolve solveWithIpopt(const CollocationNlp& nlp, const Eigen::VectorXd& z0,
                                const PlannerOptions& options, const PlanarPlan* duals) {
  CollocationSolve out;
  try {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->RethrowNonIpoptException(false);
    Ipopt::OptionsList& o = *app->Options();
    o.SetIntegerValue("print_level", options.print_level);
    o.SetStringValue("sb", "yes");
    o.SetIntegerValue("max_iter", options.max_iterations);
    o.SetNumericValue("max_cpu_time", options.time_limit_s);
    o.SetNumericValue("tol", options.tol);
    o.SetNumericValue("constr_viol_tol", options.constraint_tol);
    o.SetStringValue("linear_solver", options.linear_solver);
    o.SetStringValue("mu_strategy", "adaptive");
    o.SetStringValue("hessian_approximation", options.exact_hessian ? "exact" : "limited-memory");
    if (duals != nullptr) {
      // A primal-dual start near the solution: start the barrier small and keep the point.
      o.SetStringValue("warm_start_init_point", "yes");
      o.SetNumericValue("mu_init", options.warm_start_mu_init);
      o.SetNumericValue("warm_start_bound_push", 1e-6);
      o.SetNumericValue("warm_start_slack_bound_push", 1e-6);
      o.SetNumericValue("warm_start_mult_bound_push", 1e-6);
    }
    if (app->Initialize() != Ipopt::Solve_Succeeded) {
      out.message = "Ipopt failed to initialise";
      return out;
    }
    Ipopt::SmartPtr<CollocationTnlp> tnlp = new CollocationTnlp(nlp, z0, duals);
    const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(tnlp);
    out.iterations = tnlp->iterations;
    const bool have_z = tnlp->z.size() == nlp.numVariables();
    if (have_z) {
      out.z = tnlp->z;
      out.z_lower = tnlp->z_lower;
      out.z_upper = tnlp->z_upper;
      out.lambda = tnlp->lambda;
    }
    out.max_violation =
        have_z ? nlp.maxViolation(out.z.data()) : std::numeric_limits<double>::infinity();
    const bool feasible = out.max_violation <= 10.0 * options.constraint_tol;
    char buf[160];
    std::snprintf(buf, sizeof buf, "Ipopt status %d after %d iterations, max violation %.3g",
                  static_cast<int>(st), out.iterations, out.max_violation);
    out.message = buf;
    switch (st) {
      case Ipopt::Solve_Succeeded:
      case Ipopt::Solved_To_Acceptable_Level:
        out.status = feasible ? PlannerStatus::Solved : PlannerStatus::SolverError;
        break;
      case Ipopt::Infeasible_Problem_Detected:
        out.status = PlannerStatus::Infeasible;
        out.message = "infeasible task (locally infeasible constraints): " + out.message;
        break;
      case Ipopt::Restoration_Failed:
      case Ipopt::Search_Direction_Becomes_Too_Small:
        out.status = feasible ? PlannerStatus::SolverError : PlannerStatus::Infeasible;
        if (!feasible) out.message = "infeasible task (no feasible point found): " + out.message;
        break;
      case Ipopt::Maximum_Iterations_Exceeded:
      case Ipopt::Maximum_CpuTime_Exceeded:
        out.status = PlannerStatus::MaxIterations;
        if (!feasible) out.message = "no feasible point found (target too far?): " + out.message;
        break;
      default:
        out.status = PlannerStatus::SolverError;
    }
  } catch (const std::exception& e) {
    out.status = PlannerStatus::SolverError;
    out.message = std::string("exception: ") + e.what();
  }
  return out;
}

void solvePlan(const CollocationNlp& nlp, const PlanarPlan* warm, const PlannerOptions& options,
               PlanarPlan& plan) {
  const int N = nlp.N(), nx = nlp.nx(), nu = nlp.nu();
  Eigen::VectorXd z0 = nlp.initialGuess();
  const PlanarPlan* duals = nullptr;
  if (warm != nullptr && warm->numIntervals() == N && warm->x.rows() == nx &&
      warm->x.cols() == N + 1 && warm->u.rows() == nu && warm->x.allFinite() &&
      warm->u.allFinite()) {
    const int n = nlp.numVariables(), m = nlp.numConstraints();
    if (options.warm_start_duals && warm->bound_multipliers_lower.size() == n &&
        warm->bound_multipliers_upper.size() == n && warm->constraint_multipliers.size() == m &&
        warm->bound_multipliers_lower.allFinite() && warm->bound_multipliers_upper.allFinite() &&
        warm->constraint_multipliers.allFinite())
      duals = warm;
    for (int k = 0; k <= N; ++k) {
      z0.segment(nlp.stateIndex(k), nx) = warm->x.col(k);
      if (k < N) z0.segment(nlp.inputIndex(k), nu) = warm->u.col(k);
    }
    z0.head(nx) = nlp.lowerBounds().head(nx);  // x_0 is fixed to the task's initial state
  }
  const CollocationSolve sol = solveWithIpopt(nlp, z0, options, duals);
  plan.status = sol.status;
  plan.message = sol.message;
  plan.iterations = sol.iterations;
  plan.max_violation = sol.max_violation;
  if (sol.z.size() != nlp.numVariables()) return;
  plan.t.resize(N + 1);
  plan.x.resize(nx, N + 1);
  plan.u.resize(nu, N);
  double t = 0.0;
  for (int k = 0; k <= N; ++k) {
    plan.t[k] = t;
    plan.x.col(k) = sol.z.segment(nlp.stateIndex(k), nx);
    if (k < N) {
      plan.u.col(k) = sol.z.segment(nlp.inputIndex(k), nu);
      t += nlp.dt(k);
    }
  }
  plan.cost = nlp.cost(sol.z.data());
  plan.bound_multipliers_lower = sol.z_lower;
  plan.bound_multipliers_upper = sol.z_upper;
  plan.constraint_multipliers = sol.lambda;
}

}  // namespace pedi::detail
