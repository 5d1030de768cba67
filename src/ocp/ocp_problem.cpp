#include "pedi/ocp/ocp_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "common/finite_block.hpp"
#include "common/target_clones.hpp"

namespace pedi::ocp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Bounds [lb, ub] of one vector: NaN, lb > ub, lb = +inf or ub = -inf. One branch-free pass
// (what a per-tick check can afford; NaN fails both comparisons, hence the explicit test).
ProblemCheck checkBounds(const Eigen::VectorXd& lb, const Eigen::VectorXd& ub) {
  bool nan = false, bad = false;
  for (Eigen::Index i = 0; i < lb.size(); ++i) {
    const double l = lb[i], u = ub[i];
    nan |= (l != l) | (u != u);
    bad |= (l > u) | (l == kInf) | (u == -kInf);
  }
  if (nan) return ProblemCheck::NonFinite;
  return bad ? ProblemCheck::InconsistentBounds : ProblemCheck::Ok;
}
// How many of x[0, n) are not +-0 (NaN included): the bit patterns without the sign bit,
// compared as integers. Vectorised in the x86-64-v3 clone (64-bit lane compares need SSE4.1),
// where Eigen's count() of a floating comparison is a scalar loop.
PEDI_HOT_CLONES Eigen::Index nonZeroCount(const double* x, Eigen::Index n) {
  Eigen::Index count = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::uint64_t b;
    std::memcpy(&b, x + i, sizeof b);
    count += (b << 1) != 0;
  }
  return count;
}
// True when every entry of A off the diagonal (skip_diagonal = false: every entry) is an exact
// zero (the solvers test the cost Hessian of every stage at every call): one pass over the
// storage, the diagonal's non-zeros subtracted.
bool zeroOffDiagonal(const Eigen::MatrixXd& A, bool skip_diagonal = true) {
  Eigen::Index count = nonZeroCount(A.data(), A.size());
  if (skip_diagonal)
    for (Eigen::Index j = 0; j < std::min(A.rows(), A.cols()); ++j) count -= A(j, j) != 0.0;
  return count == 0;
}
}  // namespace

const char* toString(ProblemCheck c) {
  switch (c) {
    case ProblemCheck::Ok:
      return "ok";
    case ProblemCheck::WrongSize:
      return "wrong size";
    case ProblemCheck::NonFinite:
      return "non-finite data";
    case ProblemCheck::InconsistentBounds:
      return "inconsistent bounds";
  }
  return "?";
}

OcpProblem::OcpProblem(int N, std::shared_ptr<StageModel> model) : N_(N), model_(std::move(model)) {
  if (N_ < 1) throw std::invalid_argument("OcpProblem: N must be >= 1");
  if (!model_) throw std::invalid_argument("OcpProblem: null stage model");
  nx_ = model_->nx();
  nu_ = model_->nu();
  if (nx_ < 1 || nu_ < 0) throw std::invalid_argument("OcpProblem: bad model sizes");
  cost.resize(N_ + 1);
  for (int k = 0; k <= N_; ++k) {
    const int nu = k < N_ ? nu_ : 0;
    cost[k].Q = Eigen::MatrixXd::Zero(nx_, nx_);
    cost[k].R = Eigen::MatrixXd::Zero(nu, nu);
    cost[k].M = Eigen::MatrixXd::Zero(nx_, nu);
    cost[k].x_ref = Eigen::VectorXd::Zero(nx_);
    cost[k].u_ref = Eigen::VectorXd::Zero(nu);
    cost[k].q = Eigen::VectorXd::Zero(nx_);
    cost[k].r = Eigen::VectorXd::Zero(nu);
  }
  u_lb.assign(N_, Eigen::VectorXd::Constant(nu_, -kInf));
  u_ub.assign(N_, Eigen::VectorXd::Constant(nu_, kInf));
  x_lb.assign(N_ + 1, Eigen::VectorXd::Constant(nx_, -kInf));
  x_ub.assign(N_ + 1, Eigen::VectorXd::Constant(nx_, kInf));
  x0 = Eigen::VectorXd::Zero(nx_);
  nc_max_.resize(N_ + 1);
  ng_max_.resize(N_ + 1);
  for (int k = 0; k <= N_; ++k) {
    nc_max_[k] = model_->maxEqualities(k);
    ng_max_[k] = model_->maxInequalities(k);
    if (nc_max_[k] < 0 || ng_max_[k] < 0)
      throw std::invalid_argument("OcpProblem: negative constraint count");
  }
}

void OcpProblem::setStageWeights(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  for (int k = 0; k < N_; ++k) {
    cost[k].Q = Q;
    cost[k].R = R;
  }
}
void OcpProblem::setTerminalWeight(const Eigen::MatrixXd& S) { cost[N_].Q = S; }
void OcpProblem::setStateReference(const Eigen::VectorXd& x_ref) {
  for (auto& c : cost) c.x_ref = x_ref;
}
void OcpProblem::setInputBounds(const Eigen::VectorXd& lb, const Eigen::VectorXd& ub) {
  for (int k = 0; k < N_; ++k) {
    u_lb[k] = lb;
    u_ub[k] = ub;
  }
}

ProblemCheck OcpProblem::check(std::vector<char>* diagonal_cost) const {
  const ProblemCheck sizes = checkSizes();
  if (sizes != ProblemCheck::Ok) return sizes;
  const bool diag = diagonal_cost && static_cast<int>(diagonal_cost->size()) == N_ + 1;
  for (int k = 0; k <= N_; ++k) {
    const ProblemCheck r = checkStage(k, diag ? &(*diagonal_cost)[k] : nullptr);
    if (r != ProblemCheck::Ok) return r;
  }
  return ProblemCheck::Ok;
}

ProblemCheck OcpProblem::checkSizes() const {
  if (static_cast<int>(cost.size()) != N_ + 1 || static_cast<int>(u_lb.size()) != N_ ||
      static_cast<int>(u_ub.size()) != N_ || static_cast<int>(x_lb.size()) != N_ + 1 ||
      static_cast<int>(x_ub.size()) != N_ + 1 || x0.size() != nx_)
    return ProblemCheck::WrongSize;
  for (int k = 0; k <= N_; ++k) {
    const int nu = k < N_ ? nu_ : 0;
    const StageCost& c = cost[k];
    if (c.Q.rows() != nx_ || c.Q.cols() != nx_ || c.R.rows() != nu || c.R.cols() != nu ||
        c.M.rows() != nx_ || c.M.cols() != nu || c.x_ref.size() != nx_ || c.u_ref.size() != nu ||
        c.q.size() != nx_ || c.r.size() != nu || x_lb[k].size() != nx_ || x_ub[k].size() != nx_)
      return ProblemCheck::WrongSize;
    if (k < N_ && (u_lb[k].size() != nu_ || u_ub[k].size() != nu_)) return ProblemCheck::WrongSize;
    const int nc = model_->numEqualities(k), ng = model_->numInequalities(k);
    if (nc < 0 || nc > nc_max_[k] || ng < 0 || ng > ng_max_[k]) return ProblemCheck::WrongSize;
  }
  if (!allFiniteEntries(x0)) return ProblemCheck::NonFinite;
  return ProblemCheck::Ok;
}

ProblemCheck OcpProblem::checkStage(int k, char* diagonal_cost) const {
  const StageCost& c = cost[k];
  if (!allFiniteEntries(c.Q) || !allFiniteEntries(c.R) || !allFiniteEntries(c.M) ||
      !allFiniteEntries(c.x_ref) || !allFiniteEntries(c.u_ref) || !allFiniteEntries(c.q) ||
      !allFiniteEntries(c.r))
    return ProblemCheck::NonFinite;
  if (diagonal_cost)
    *diagonal_cost = zeroOffDiagonal(c.R) && zeroOffDiagonal(c.Q) && zeroOffDiagonal(c.M, false);
  const ProblemCheck bx = checkBounds(x_lb[k], x_ub[k]);
  const ProblemCheck bu = k < N_ ? checkBounds(u_lb[k], u_ub[k]) : ProblemCheck::Ok;
  if (bx == ProblemCheck::NonFinite || bu == ProblemCheck::NonFinite)
    return ProblemCheck::NonFinite;
  if (bx != ProblemCheck::Ok) return bx;
  return bu;
}

double OcpProblem::objective(const std::vector<Eigen::VectorXd>& x,
                             const std::vector<Eigen::VectorXd>& u) const {
  double f = 0.0;
  for (int k = 0; k <= N_; ++k) {
    const StageCost& c = cost[k];
    const Eigen::VectorXd dx = x[k] - c.x_ref;
    f += 0.5 * dx.dot(c.Q * dx) + c.q.dot(x[k]);
    if (k < N_) {
      const Eigen::VectorXd du = u[k] - c.u_ref;
      f += 0.5 * du.dot(c.R * du) + dx.dot(c.M * du) + c.r.dot(u[k]);
    }
  }
  return f;
}

void OcpSolution::resize(const OcpProblem& p) {
  const int N = p.N(), nx = p.nx(), nu = p.nu();
  x.assign(N + 1, Eigen::VectorXd::Zero(nx));
  u.assign(N, Eigen::VectorXd::Zero(nu));
  lam.assign(N + 1, Eigen::VectorXd::Zero(nx));
  mu.resize(N + 1);
  z.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    mu[k] = Eigen::VectorXd::Zero(p.maxEqualities(k));
    z[k] = Eigen::VectorXd::Zero(p.maxInequalities(k));
  }
  z_u_lb.assign(N, Eigen::VectorXd::Zero(nu));
  z_u_ub.assign(N, Eigen::VectorXd::Zero(nu));
  z_x_lb.assign(N + 1, Eigen::VectorXd::Zero(nx));
  z_x_ub.assign(N + 1, Eigen::VectorXd::Zero(nx));
}

}  // namespace pedi::ocp
