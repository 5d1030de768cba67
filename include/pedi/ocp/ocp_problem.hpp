#pragma once
// A stage-wise optimal control problem (Fatrop / acados style):
//
//   min   sum_{k<N} l_k(x_k, u_k) + l_N(x_N)
//   s.t.  x_0 = x0                                   (initial state)
//         x_{k+1} = F_k(x_k, u_k)         k < N      (StageModel::dynamics)
//         c_k(x_k, u_k) = 0               k <= N     (StageModel::equalities)
//         g_k(x_k, u_k) <= 0              k <= N     (StageModel::inequalities)
//         u_lb_k <= u_k <= u_ub_k         k < N      (+-inf where absent)
//         x_lb_k <= x_k <= x_ub_k         1 <= k <= N (bounds on x_0 are ignored: x_0 is fixed)
//
// with quadratic (least-squares) stage costs, dx = x - x_ref_k, du = u - u_ref_k,
//   l_k = 1/2 dx' Q_k dx + 1/2 du' R_k du + dx' M_k du + q_k' x + r_k' u,
//   l_N = 1/2 dx' Q_N dx + q_N' x            (Q_N is the terminal weight S).
// Note the 1/2: the paper's ||x - x_des||^2_Q is 1/2 (x-x_des)'Q(x-x_des) here.
//
// All sizes are fixed at construction. The per-solve data (references, weights, bounds, x0)
// are plain public members that the caller edits in place between solves (same sizes).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "pedi/ocp/stage_model.hpp"

namespace pedi::ocp {

struct StageCost {
  Eigen::MatrixXd Q;      ///< nx x nx, symmetric positive semidefinite
  Eigen::MatrixXd R;      ///< nu x nu, symmetric (positive definite recommended); 0x0 at k = N
  Eigen::MatrixXd M;      ///< nx x nu cross weight; nx x 0 at k = N
  Eigen::VectorXd x_ref;  ///< nx
  Eigen::VectorXd u_ref;  ///< nu (size 0 at k = N)
  Eigen::VectorXd q;      ///< nx linear term (usually 0)
  Eigen::VectorXd r;      ///< nu linear term (usually 0)
};

/// What is wrong with a problem (ProblemCheck::Ok when it can be solved).
enum class ProblemCheck {
  Ok,
  WrongSize,          ///< a member has the wrong size, or a constraint count exceeds its maximum
  NonFinite,          ///< NaN/Inf in x0, references, weights or bounds (+-inf bounds are fine)
  InconsistentBounds  ///< some lower bound exceeds its upper bound
};
const char* toString(ProblemCheck c);

class OcpProblem {
 public:
  /// N >= 1 stages; the model must outlive the problem (held by shared_ptr).
  OcpProblem(int N, std::shared_ptr<StageModel> model);

  int N() const { return N_; }
  int nx() const { return nx_; }
  int nu() const { return nu_; }
  StageModel& model() const { return *model_; }
  const std::shared_ptr<StageModel>& modelPtr() const { return model_; }

  /// Maximum constraint counts per stage (queried from the model once, at construction).
  int maxEqualities(int k) const { return nc_max_[k]; }
  int maxInequalities(int k) const { return ng_max_[k]; }

  std::vector<StageCost> cost;              ///< N+1 entries (the last is the terminal cost)
  std::vector<Eigen::VectorXd> u_lb, u_ub;  ///< N entries, size nu; default -inf / +inf
  std::vector<Eigen::VectorXd> x_lb, x_ub;  ///< N+1 entries, size nx; default -inf / +inf
  Eigen::VectorXd x0;                       ///< measured initial state (nx)

  /// Convenience setters (same weights on every stage 0..N-1 / the terminal stage).
  void setStageWeights(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);
  void setTerminalWeight(const Eigen::MatrixXd& S);
  void setStateReference(const Eigen::VectorXd& x_ref);                       ///< all stages 0..N
  void setInputBounds(const Eigen::VectorXd& lb, const Eigen::VectorXd& ub);  ///< all stages

  /// Checks sizes, finiteness and bound consistency. Does not allocate. With `diagonal_cost`
  /// (N+1 entries; left alone otherwise), also records per stage whether the cost Hessian
  /// [R M'; M Q] is diagonal (exact zeros off the diagonal, M = 0), in the same pass over the
  /// weights (a solver needs both per call).
  ProblemCheck check(std::vector<char>* diagonal_cost = nullptr) const;
  /// check() in parts, for a solver that checks the stages on several threads: checkSizes()
  /// (all sizes and constraint counts, and that x0 is finite), then checkStage(k) for each
  /// stage (finiteness of its cost data, its bounds; `diagonal_cost` as above, one entry). check()
  /// is checkSizes() followed by checkStage(0..N), returning the first failure. checkStage()
  /// assumes checkSizes() passed.
  ProblemCheck checkSizes() const;
  ProblemCheck checkStage(int k, char* diagonal_cost = nullptr) const;

  /// Objective value at a trajectory (x: N+1 states, u: N inputs).
  double objective(const std::vector<Eigen::VectorXd>& x,
                   const std::vector<Eigen::VectorXd>& u) const;

 private:
  int N_;
  int nx_;
  int nu_;
  std::shared_ptr<StageModel> model_;
  std::vector<int> nc_max_;
  std::vector<int> ng_max_;
};

/// A primal-dual trajectory. Multiplier conventions (Lagrangian
/// L = f + lam_0'(x0 - x_0) + sum lam_{k+1}'(F_k - x_{k+1}) + sum mu_k'c_k + sum z_k'g_k + bounds):
struct OcpSolution {
  std::vector<Eigen::VectorXd> x;    ///< N+1 states
  std::vector<Eigen::VectorXd> u;    ///< N inputs
  std::vector<Eigen::VectorXd> lam;  ///< N+1 dynamics multipliers (lam[0]: initial state)
  std::vector<Eigen::VectorXd> mu;   ///< N+1 equality multipliers, sized maxEqualities(k)
  std::vector<Eigen::VectorXd> z;  ///< N+1 inequality multipliers (>= 0), sized maxInequalities(k)
  std::vector<Eigen::VectorXd> z_u_lb, z_u_ub;  ///< N bound multipliers (>= 0), size nu
  std::vector<Eigen::VectorXd> z_x_lb, z_x_ub;  ///< N+1 bound multipliers (>= 0), size nx

  OcpSolution() = default;
  explicit OcpSolution(const OcpProblem& p) { resize(p); }
  void resize(const OcpProblem& p);  ///< allocates; zero-fills
};

}  // namespace pedi::ocp
