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
  CollocationTnlp(const CollocationNlp& nlp, const Eigen::VectorXd& z0) : nlp_(nlp), z0_(z0) {}

  Eigen::VectorXd z;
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
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = z0_[i];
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
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    z = Eigen::Map<const Eigen::VectorXd>(x, n);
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
};
}  // namespace

CollocationSolve solveWithIpopt(const CollocationNlp& nlp, const Eigen::VectorXd& z0,
                                const PlannerOptions& options) {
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
    if (app->Initialize() != Ipopt::Solve_Succeeded) {
      out.message = "Ipopt failed to initialise";
      return out;
    }
    Ipopt::SmartPtr<CollocationTnlp> tnlp = new CollocationTnlp(nlp, z0);
    const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(tnlp);
    out.iterations = tnlp->iterations;
    const bool have_z = tnlp->z.size() == nlp.numVariables();
    if (have_z) out.z = tnlp->z;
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

}  // namespace pedi::detail
