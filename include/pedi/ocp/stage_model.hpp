#pragma once
// The user's side of a stage-wise optimal control problem: dynamics, equality and inequality
// constraints of each stage, with their Jacobians, written into buffers the solver owns.
//
// A stage model serves all stages of one horizon; the stage index k is passed to every call, so
// one object can implement a mode schedule (e.g. the NMPC maps the contact mode of stage k to
// the constraint set it returns for k). Stages are k = 0..N-1 (state and input) and the terminal
// stage k = N (state only: there `u` has size 0 and every `*u` Jacobian has 0 columns).
//
// Every call writes into pre-sized buffers and must not allocate when used from a real-time loop.
// Return false when the evaluation failed (e.g. NaN); the solver then treats the point as invalid
// (a line-search trial is rejected; at the initial point solve() returns NumericalFailure).
#include <Eigen/Core>

namespace pedi::ocp {

using ConstVecRef = Eigen::Ref<const Eigen::VectorXd>;
using VecRef = Eigen::Ref<Eigen::VectorXd>;
using MatRef = Eigen::Ref<Eigen::MatrixXd>;
using BoolMatrix = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>;

/// Which of a solver's threads is calling into the stage model: 0 on the thread that called
/// the solver, 1..maxConcurrentStages()-1 on its helper threads. A model that supports
/// concurrent stages keeps one set of scratch buffers per worker and picks it with this.
int currentStageWorker();

class StageModel {
 public:
  StageModel(int nx, int nu) : nx_(nx), nu_(nu) {}
  virtual ~StageModel() = default;

  /// How many threads may call this model at the same time, each for a different stage k
  /// (dynamics, equalities, inequalities, constraintHessian; never two calls for one k at once;
  /// the const size queries numEqualities / numInequalities too). 1 (the default): calls are
  /// never concurrent. A solver with more threads
  /// (RiccatiIpmOptions::num_threads) uses at most this many.
  virtual int maxConcurrentStages() const { return 1; }

  int nx() const { return nx_; }  ///< state size (all stages)
  int nu() const { return nu_; }  ///< input size (stages 0..N-1)

  /// x_next = F_k(x, u), k = 0..N-1. When `jac`, also A = dF/dx (nx x nx) and B = dF/du
  /// (nx x nu); otherwise A and B must be left alone. Buffers are NOT cleared by the caller.
  virtual bool dynamics(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef x_next, MatRef A,
                        MatRef B, bool jac) = 0;

  /// Largest number of equalities stage k will ever have (sizes the solver's memory).
  virtual int maxEqualities(int k) const {
    (void)k;
    return 0;
  }
  /// Equalities stage k has in the next solve (0 <= n <= maxEqualities(k)); may change between
  /// solves without reallocation.
  virtual int numEqualities(int k) const { return maxEqualities(k); }
  /// c_k(x, u) = 0 with Cx = dc/dx (n x nx), Cu = dc/du (n x nu), n = numEqualities(k).
  virtual bool equalities(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef c, MatRef Cx,
                          MatRef Cu, bool jac) {
    (void)k, (void)x, (void)u, (void)c, (void)Cx, (void)Cu, (void)jac;
    return true;
  }

  virtual int maxInequalities(int k) const {
    (void)k;
    return 0;
  }
  virtual int numInequalities(int k) const { return maxInequalities(k); }
  /// g_k(x, u) <= 0 with Gx = dg/dx (n x nx), Gu = dg/du (n x nu), n = numInequalities(k).
  virtual bool inequalities(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef g, MatRef Gx,
                            MatRef Gu, bool jac) {
    (void)k, (void)x, (void)u, (void)g, (void)Gx, (void)Gu, (void)jac;
    return true;
  }

  /// True when constraintHessian() is implemented; the solvers then use the exact Lagrangian
  /// Hessian (CommonSolverOptions::exact_hessian), otherwise Gauss-Newton (the cost's Hessian).
  virtual bool hasConstraintHessian() const { return false; }
  /// Adds (+=) the constraint curvature of stage k at (x, u),
  ///   sum_i lam_next_i d2F_k,i + sum_j mu_j d2c_k,j + sum_l z_l d2g_k,l   (d2 w.r.t. [x; u]),
  /// into the blocks Hxx (nx x nx, both triangles), Hxu = d2/dx du (nx x nu) and Huu (nu x nu,
  /// both triangles) of the Lagrangian Hessian. lam_next is the multiplier of
  /// x_{k+1} = F_k(x, u) (size nx; size 0 at k = N), mu and z those of the current
  /// equalities / inequalities (sizes numEqualities(k), numInequalities(k)); the signs follow
  /// OcpSolution's Lagrangian. Must not allocate; return false on failure.
  virtual bool constraintHessian(int k, const ConstVecRef& x, const ConstVecRef& u,
                                 const ConstVecRef& lam_next, const ConstVecRef& mu,
                                 const ConstVecRef& z, MatRef Hxx, MatRef Hxu, MatRef Huu) {
    (void)k, (void)x, (void)u, (void)lam_next, (void)mu, (void)z, (void)Hxx, (void)Hxu, (void)Huu;
    return false;
  }
  /// Optional structural sparsity of constraintHessian() at stage k for the current sizes
  /// (true = may be nonzero; Hxx and Huu: both triangles); the default is dense. Only the sparse
  /// (Ipopt) back end uses it. Must not depend on the evaluation point.
  virtual void constraintHessianSparsity(int k, Eigen::Ref<BoolMatrix> Hxx,
                                         Eigen::Ref<BoolMatrix> Hxu,
                                         Eigen::Ref<BoolMatrix> Huu) const {
    (void)k;
    Hxx.setConstant(true);
    Hxu.setConstant(true);
    Huu.setConstant(true);
  }

  /// Optional structural sparsity of the constraint Jacobians of stage k at its current sizes
  /// (true = may be nonzero); the default is dense. Only the sparse (Ipopt) back end uses it.
  virtual void constraintSparsity(int k, Eigen::Ref<BoolMatrix> Cx, Eigen::Ref<BoolMatrix> Cu,
                                  Eigen::Ref<BoolMatrix> Gx, Eigen::Ref<BoolMatrix> Gu) const {
    (void)k;
    Cx.setConstant(true);
    Cu.setConstant(true);
    Gx.setConstant(true);
    Gu.setConstant(true);
  }

  /// Optional structural sparsity of A and B (true = may be nonzero); the default is dense.
  /// The Ipopt back end's Jacobian and the Riccati solver's sparse products with [B A] use it
  /// (RiccatiIpmOptions::sparse_dynamics_density). Must not depend on the evaluation point.
  virtual void dynamicsSparsity(int k, Eigen::Ref<BoolMatrix> A, Eigen::Ref<BoolMatrix> B) const {
    (void)k;
    A.setConstant(true);
    B.setConstant(true);
  }

 private:
  int nx_;
  int nu_;
};

}  // namespace pedi::ocp
