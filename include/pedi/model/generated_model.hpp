#pragma once
// Eigen wrapper over one generated model (pedi/generated/*.hpp): value, exact Jacobians and the
// semi-implicit Euler step, with size and finiteness checks. The raw generated functions are the
// unchecked fast path that solvers call directly.

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

#include "pedi/generated/param_layout.hpp"
#include "pedi/model/trb_params.hpp"

namespace pedi {

namespace detail {
inline void requireFinite(const double* v, int n, const char* model, const char* what) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw std::invalid_argument(std::string(model) + ": " + what + "[" + std::to_string(i) +
                                  "] is not finite (" + std::to_string(v[i]) + ")");
}
template <class Vec>
void requireSize(const Vec& v, int n, const char* model, const char* what) {
  if (v.size() != n)
    throw std::invalid_argument(std::string(model) + ": " + what + " has size " +
                                std::to_string(v.size()) + ", expected " + std::to_string(n));
}
}  // namespace detail

/// Traits: static constexpr int kNq, kNx, kNu; static constexpr const char* kName;
/// static functions qdd, qddJac, step, stepJac with the generated signatures.
template <class Traits>
class GeneratedModel {
 public:
  static constexpr int kNq = Traits::kNq;
  static constexpr int kNx = Traits::kNx;
  static constexpr int kNu = Traits::kNu;
  using State = Eigen::Matrix<double, kNx, 1>;
  using Input = Eigen::Matrix<double, kNu, 1>;
  using Accel = Eigen::Matrix<double, kNq, 1>;
  using StateJacobian = Eigen::Matrix<double, kNq, kNx>;  ///< d qdd / d x
  using InputJacobian = Eigen::Matrix<double, kNq, kNu>;  ///< d qdd / d u
  using StepA = Eigen::Matrix<double, kNx, kNx>;
  using StepB = Eigen::Matrix<double, kNx, kNu>;

  explicit GeneratedModel(const TrbParams& params) : params_(params) {
    params_.validate();
    params_.toArray(p_);
  }

  const TrbParams& params() const { return params_; }
  /// The runtime parameter array the generated functions take.
  const double* paramArray() const { return p_; }

  /// Generalized accelerations qdd = f(x, u).
  Accel qdd(const Eigen::Ref<const Eigen::VectorXd>& x,
            const Eigen::Ref<const Eigen::VectorXd>& u) const {
    check(x, u);
    Accel out;
    Traits::qdd(x.data(), u.data(), p_, out.data());
    checkResult(out.data(), kNq);
    return out;
  }
  /// qdd and its exact Jacobians.
  void qddJacobians(const Eigen::Ref<const Eigen::VectorXd>& x,
                    const Eigen::Ref<const Eigen::VectorXd>& u, Accel& qdd, StateJacobian& dx,
                    InputJacobian& du) const {
    check(x, u);
    Traits::qddJac(x.data(), u.data(), p_, qdd.data(), dx.data(), du.data());
    checkResult(qdd.data(), kNq);
  }
  /// Semi-implicit Euler step (paper eq. 16).
  State step(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& u,
             double dt) const {
    check(x, u);
    checkDt(dt);
    State out;
    Traits::step(x.data(), u.data(), p_, dt, out.data());
    checkResult(out.data(), kNx);
    return out;
  }
  /// Step with A = dx+/dx and B = dx+/du.
  void stepJacobians(const Eigen::Ref<const Eigen::VectorXd>& x,
                     const Eigen::Ref<const Eigen::VectorXd>& u, double dt, State& x_next, StepA& A,
                     StepB& B) const {
    check(x, u);
    checkDt(dt);
    Traits::stepJac(x.data(), u.data(), p_, dt, x_next.data(), A.data(), B.data());
    checkResult(x_next.data(), kNx);
  }

 protected:
  void check(const Eigen::Ref<const Eigen::VectorXd>& x,
             const Eigen::Ref<const Eigen::VectorXd>& u) const {
    detail::requireSize(x, kNx, Traits::kName, "state x");
    detail::requireSize(u, kNu, Traits::kName, "input u");
    detail::requireFinite(x.data(), kNx, Traits::kName, "x");
    detail::requireFinite(u.data(), kNu, Traits::kName, "u");
  }
  /// Finite inputs give a non-finite result only where the leg geometry is singular.
  static void checkResult(const double* v, int n) {
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(v[i]))
        throw std::domain_error(std::string(Traits::kName) +
                                ": non-finite result; the state is outside the model's domain "
                                "(a wheel centre within |delta| of its hip-roll axis, or pitch at "
                                "+-90 deg where the Euler rates are singular)");
  }
  static void checkDt(double dt) {
    if (!std::isfinite(dt) || dt <= 0.0)
      throw std::invalid_argument(std::string(Traits::kName) + ": dt must be finite and > 0, got " +
                                  std::to_string(dt));
  }

  TrbParams params_;
  double p_[generated::kNumParams];
};

}  // namespace pedi
