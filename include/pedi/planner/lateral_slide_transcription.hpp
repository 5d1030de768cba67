#pragma once
// The lateral-slide task transcribed into a sparse NLP (solver independent; LateralSlidePlanner
// hands it to Ipopt): the frontal model on the shared semi-implicit Euler collocation
// (pedi/planner/collocation_nlp.hpp), one wheel on the object, the other on the ground.
//
// Variables z = [x_0, u_0, ..., u_{N-1}, x_N] (16 + 9 per interval, 16 last).
// Bounds: x_0 = x_init, rest at x_N with x_init's torso height and roll; the ground wheel's (y, z)
// and the object wheel's z fixed (neither wheel can slide sideways; the object's top is flat);
// stick: ydot_o(t_{k+1}) = 0, slip: 0 <= d ydot_o <= v_o,max; |roll|, |ydot_t|; |f_y|, |f_z| per
// leg, lambda_z per wheel. Rows per interval: dynamics (16), friction cones |lambda_y| <= mu
// lambda_z of both wheels (4), Coulomb law of the object-ground contact with N = lambda_z,object
// wheel + m_o g (2 stick / 1 slip), hip-roll torque |tau_i| <= tau_max of both legs (2, the only
// nonlinear task rows). Rows per knot k >= 1: the object wheel moves with the object, ydot_w -
// ydot_o = 0 (1); leg box y_w - y_t and z_t - z_w per wheel (4). One row per slip phase: y_o(end) -
// y_o(start) = d D.
#include <Eigen/Core>
#include <vector>

#include "pedi/planner/collocation_nlp.hpp"
#include "pedi/planner/lateral_slide_problem.hpp"

namespace pedi {

class LateralSlideTranscription : public CollocationNlp {
 public:
  explicit LateralSlideTranscription(const LateralSlideProblem& problem);

  const std::vector<bool>& slip() const { return sched_.slip; }
  const std::vector<int>& slipDirection() const { return sched_.slip_direction; }
  const LateralSlideProblem& problem() const { return prob_; }
  /// Standing still at x_init with static forces (the slip intervals' f_o on the Coulomb law).
  Eigen::VectorXd initialGuess() const override;

 private:
  double taskCost(const double*) const override { return 0.0; }
  void addTaskCostGradient(const double*, double*) const override {}
  void taskConstraints(const double* z, double* g) const override;
  void taskJacobianValues(const double* z, double* values) const override;
  void addTaskHessianValues(const double* z, double sigma, const double* lambda,
                            double* values) const override;

  LateralSlideProblem prob_;
  IntervalSchedule sched_;
  int ow_ = 1, gw_ = 0;  // object wheel, ground wheel
  // Row layout.
  std::vector<int> cone_row_, coul_row_, tau_row_;        // per interval
  std::vector<int> roll_row_, box_row_;                   // per knot (-1: none)
  std::vector<int> slide_row_, slide_start_, slide_end_;  // per slip phase: row, knots
  std::vector<int> tau_jac_, tau_hes_;  // per interval: first slot of the torque rows' entries
};

}  // namespace pedi
