#include "pedi/ocp/ocp_problem.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pedi::ocp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class D>
bool finite(const Eigen::DenseBase<D>& m) {
  // one vectorised pass: a sum is finite iff every entry is (overflow of huge finite entries
  // is reported as non-finite, the safe side)
  return std::isfinite(m.sum());
}
template <class D>
bool noNan(const Eigen::DenseBase<D>& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (std::isnan(m(i, j))) return false;
  return true;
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

ProblemCheck OcpProblem::check() const {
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
  if (!finite(x0)) return ProblemCheck::NonFinite;
  for (int k = 0; k <= N_; ++k) {
    const StageCost& c = cost[k];
    if (!finite(c.Q) || !finite(c.R) || !finite(c.M) || !finite(c.x_ref) || !finite(c.u_ref) ||
        !finite(c.q) || !finite(c.r) || !noNan(x_lb[k]) || !noNan(x_ub[k]))
      return ProblemCheck::NonFinite;
    if ((x_lb[k].array() > x_ub[k].array()).any() || (x_lb[k].array() == kInf).any() ||
        (x_ub[k].array() == -kInf).any())
      return ProblemCheck::InconsistentBounds;
    if (k < N_) {
      if (!noNan(u_lb[k]) || !noNan(u_ub[k])) return ProblemCheck::NonFinite;
      if ((u_lb[k].array() > u_ub[k].array()).any() || (u_lb[k].array() == kInf).any() ||
          (u_ub[k].array() == -kInf).any())
        return ProblemCheck::InconsistentBounds;
    }
  }
  return ProblemCheck::Ok;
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
