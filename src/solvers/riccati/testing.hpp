#pragma once
// Test hooks of the Riccati IPM (not part of the installed API): one Newton or chord step at
// the current guess, copied out with its Newton system. They allocate; not real-time.
#include <Eigen/Core>
#include <vector>

#include "pedi/solvers/riccati_ipm_solver.hpp"

namespace pedi::ocp {

/// One stage of the Newton system solved by the recursion.
struct NewtonSystemDump {
  std::vector<Eigen::MatrixXd> H;  ///< condensed Hessian, [u; x] order, (nu+nx)^2 (nx^2 at N)
  std::vector<Eigen::VectorXd> h;  ///< condensed gradient
  std::vector<Eigen::MatrixXd> A, B;
  std::vector<Eigen::VectorXd> b;  ///< dx_{k+1} = A dx_k + B du_k + b_k
  std::vector<Eigen::MatrixXd> Cx, Cu;
  std::vector<Eigen::VectorXd> c;                ///< Cx dx + Cu du + c = 0 (active rows)
  Eigen::VectorXd dx0;                           ///< dx_0 = x0 - x_0
  std::vector<Eigen::VectorXd> dx, du, lam, mu;  ///< the recursion's solution (new multipliers)
};

struct RiccatiIpmTesting {
  /// Linearises at the current guess with barrier parameter mu, runs the recursion and copies
  /// the Newton system and its solution out. `eliminate_in_condensation`: the constraint rows
  /// are eliminated while condensing (as the factorisations without evaluated curvature do),
  /// the recursion redoing it where a later stage propagates rows; else in the recursion.
  static bool newtonStep(RiccatiIpmSolver& solver, double mu, NewtonSystemDump& out,
                         bool eliminate_in_condensation = false);
  /// A chord step at the current guess on the factorisation made by the last newtonStep()
  /// (whose evaluation it keeps), copied out as newtonStep() does; h, b, c and dx0 are the
  /// chord step's right-hand sides, H, A, B, Cx, Cu the factorisation's.
  static bool chordStep(RiccatiIpmSolver& solver, double mu, NewtonSystemDump& out);
};

}  // namespace pedi::ocp
