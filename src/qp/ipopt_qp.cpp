#include "pedi/qp/ipopt_qp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <cmath>
#include <exception>
#include <limits>

namespace pedi {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInf = 1e20;

double clampInf(double v) {
  if (v >= kIpoptInf) return kIpoptInf;
  if (v <= -kIpoptInf) return -kIpoptInf;
  return v;
}

class QpTnlp : public Ipopt::TNLP {
 public:
  QpTnlp(const DenseQpData& data, IpoptQpResult& out, const Eigen::VectorXd* start)
      : d_(data), out_(out), start_(start) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Index>(d_.g.size());
    m = static_cast<Index>(d_.A_eq.rows() + d_.C.rows());
    nnz_jac_g = m * n;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = clampInf(d_.lb[j]);
      x_u[j] = clampInf(d_.ub[j]);
    }
    const Index ne = static_cast<Index>(d_.A_eq.rows());
    for (Index i = 0; i < ne; ++i) g_l[i] = g_u[i] = d_.b_eq[i];
    for (Index i = ne; i < m; ++i) {
      g_l[i] = clampInf(d_.l[i - ne]);
      g_u[i] = clampInf(d_.u[i - ne]);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x) {
      for (Index j = 0; j < n; ++j) x[j] = start_ ? (*start_)[j] : 0.0;
    }
    if (init_z) {
      for (Index j = 0; j < n; ++j) z_L[j] = z_U[j] = 0.0;
    }
    if (init_lambda) {
      for (Index i = 0; i < m; ++i) lambda[i] = 0.0;
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    Eigen::Map<const Eigen::VectorXd> z(x, n);
    obj = 0.5 * z.dot(d_.H * z) + d_.g.dot(z);
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    Eigen::Map<const Eigen::VectorXd> z(x, n);
    Eigen::Map<Eigen::VectorXd>(grad, n) = d_.H * z + d_.g;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    Eigen::Map<const Eigen::VectorXd> z(x, n);
    Eigen::Map<Eigen::VectorXd> gv(g, m);
    const Index ne = static_cast<Index>(d_.A_eq.rows());
    gv.head(ne) = d_.A_eq * z;
    gv.tail(m - ne) = d_.C * z;
    return true;
  }

  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    const Index ne = static_cast<Index>(d_.A_eq.rows());
    Index k = 0;
    for (Index i = 0; i < m; ++i) {
      for (Index j = 0; j < n; ++j, ++k) {
        if (values == nullptr) {
          iRow[k] = i;
          jCol[k] = j;
        } else {
          values[k] = i < ne ? d_.A_eq(i, j) : d_.C(i - ne, j);
        }
      }
    }
    return true;
  }

  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    Index k = 0;
    for (Index i = 0; i < n; ++i) {
      for (Index j = 0; j <= i; ++j, ++k) {
        if (values == nullptr) {
          iRow[k] = i;
          jCol[k] = j;
        } else {
          values[k] = obj_factor * d_.H(i, j);
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index m, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    const Index ne = static_cast<Index>(d_.A_eq.rows());
    out_.z = Eigen::Map<const Eigen::VectorXd>(x, n);
    out_.y = Eigen::Map<const Eigen::VectorXd>(lambda, ne);
    out_.mu = Eigen::Map<const Eigen::VectorXd>(lambda + ne, m - ne);
    out_.objective = obj_value;
  }

 private:
  const DenseQpData& d_;
  IpoptQpResult& out_;
  const Eigen::VectorXd* start_;
};

const char* statusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    default:
      return "Other";
  }
}

}  // namespace

struct IpoptQpSolver::Impl {
  int n, n_eq, n_ineq;
  IpoptQpSettings settings;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  bool initialized = false;
  IpoptQpResult result;
  Eigen::VectorXd last;
  bool have_last = false;
};

IpoptQpSolver::IpoptQpSolver(int n, int n_eq, int n_ineq, IpoptQpSettings settings)
    : impl_(std::make_unique<Impl>()) {
  impl_->n = n;
  impl_->n_eq = n_eq;
  impl_->n_ineq = n_ineq;
  impl_->settings = settings;
  try {
    impl_->app = IpoptApplicationFactory();
    auto opts = impl_->app->Options();
    opts->SetNumericValue("tol", settings.tol);
    opts->SetNumericValue("constr_viol_tol", settings.tol);
    opts->SetNumericValue("dual_inf_tol", settings.tol);
    opts->SetNumericValue("compl_inf_tol", settings.tol);
    opts->SetIntegerValue("max_iter", settings.max_iter);
    opts->SetIntegerValue("print_level", settings.print_level);
    opts->SetStringValue("sb", "yes");
    opts->SetStringValue("hessian_constant", "yes");
    opts->SetStringValue("jac_c_constant", "yes");
    opts->SetStringValue("jac_d_constant", "yes");
    opts->SetNumericValue("bound_relax_factor", 0.0);
    opts->SetStringValue("honor_original_bounds", "yes");
    if (!settings.linear_solver.empty()) {
      opts->SetStringValue("linear_solver", settings.linear_solver);
    }
    impl_->initialized = impl_->app->Initialize() == Ipopt::Solve_Succeeded;
  } catch (const std::exception&) {
    impl_->initialized = false;
  }
}

IpoptQpSolver::~IpoptQpSolver() = default;

const IpoptQpResult& IpoptQpSolver::result() const { return impl_->result; }

const IpoptQpResult& IpoptQpSolver::solve(const DenseQpData& d) {
  IpoptQpResult& res = impl_->result;
  res = IpoptQpResult{};
  const int n = impl_->n, ne = impl_->n_eq, ni = impl_->n_ineq;
  const bool sizes_ok = d.H.rows() == n && d.H.cols() == n && d.g.size() == n &&
                        d.A_eq.rows() == ne && d.A_eq.cols() == n && d.b_eq.size() == ne &&
                        d.C.rows() == ni && d.C.cols() == n && d.l.size() == ni &&
                        d.u.size() == ni && d.lb.size() == n && d.ub.size() == n;
  if (!sizes_ok || !d.H.allFinite() || !d.g.allFinite() || !d.A_eq.allFinite() ||
      !d.b_eq.allFinite() || !d.C.allFinite() || d.l.hasNaN() || d.u.hasNaN() || d.lb.hasNaN() ||
      d.ub.hasNaN() || !impl_->initialized) {
    res.status = QpStatus::InvalidInput;
    return res;
  }
  try {
    const bool warm = impl_->settings.warm_start && impl_->have_last;
    impl_->app->Options()->SetStringValue("warm_start_init_point", "no");
    Ipopt::SmartPtr<Ipopt::TNLP> nlp = new QpTnlp(d, res, warm ? &impl_->last : nullptr);
    const Ipopt::ApplicationReturnStatus st = impl_->app->OptimizeTNLP(nlp);
    res.ipopt_status = static_cast<int>(st);
    res.ipopt_message = statusName(st);
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics();
    res.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : -1;
    switch (st) {
      case Ipopt::Solve_Succeeded:
      case Ipopt::Solved_To_Acceptable_Level:
        res.status = QpStatus::Solved;
        break;
      case Ipopt::Infeasible_Problem_Detected:
        res.status = QpStatus::Infeasible;
        break;
      case Ipopt::Maximum_Iterations_Exceeded:
        res.status = QpStatus::MaxIterations;
        break;
      default:
        res.status = QpStatus::NumericalFailure;
    }
    if (res.status == QpStatus::Solved && res.z.size() == n) {
      impl_->last = res.z;
      impl_->have_last = true;
    }
  } catch (const std::exception&) {
    res.status = QpStatus::NumericalFailure;
    res.ipopt_message = "exception";
  }
  return res;
}

}  // namespace pedi
