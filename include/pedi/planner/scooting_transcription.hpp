#pragma once
// The scooting task transcribed into a sparse NLP (solver independent; ScootingPlanner hands it
// to Ipopt): the sagittal model on the shared semi-implicit Euler collocation
// (pedi/planner/collocation_nlp.hpp). The rule matches the per-interval stick/slip schedule s_k
// exactly (the stick row sdot_o(t_{k+1}) = 0 pins x_o over the whole interval) and is the
// discretisation the TRBO NMPC tracks with; its Jacobian is the generated sagittal_qdd_jac_nz
// non-zeros (17 per interval) plus identities, the Lagrangian Hessian the generated weighted
// sagittal_qdd_hess_nz (4 per interval) plus the quadratic cost.
//
// Variables z = [x_0, u_0, x_1, u_1, ..., u_{N-1}, x_N] (14 + 6 per interval, 14 last).
// Rows: dynamics (14 per interval), wheel-object friction cone (2 per on-object interval),
// Coulomb law of the object-ground contact (2 per stick / 1 per slip interval), rolling on the
// moving object (1 per on-object knot), leg box |x_t - x_w| (1 per knot), periodicity (2).
#include <Eigen/Core>
#include <vector>

#include "pedi/planner/collocation_nlp.hpp"
#include "pedi/planner/scooting_problem.hpp"

namespace pedi {

class ScootingTranscription : public CollocationNlp {
 public:
  explicit ScootingTranscription(const ScootingProblem& problem);

  const std::vector<bool>& slip() const { return slip_; }
  const std::vector<bool>& onObject() const { return on_; }
  const ScootingProblem& problem() const { return prob_; }
  /// Standing still at x_init with static forces.
  Eigen::VectorXd initialGuess() const override;

 private:
  double taskCost(const double* z) const override;
  void addTaskCostGradient(const double* z, double* grad) const override;
  void taskConstraints(const double* z, double* g) const override;
  void taskJacobianValues(const double*, double*) const override {}  // all task rows linear
  void addTaskHessianValues(const double*, double, const double*, double*) const override {}

  ScootingProblem prob_;
  std::vector<bool> slip_, on_;
  std::vector<int> slip_dir_;
  // Row layout.
  std::vector<int> coul_row_, cone_row_;  // per interval (-1: none)
  std::vector<int> roll_row_, box_row_;   // per knot (-1: none)
  int periodic_row_ = -1;
};

}  // namespace pedi
