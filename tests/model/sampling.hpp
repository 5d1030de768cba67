#pragma once
// Random but physically meaningful states and inputs for the model tests.

#include <Eigen/Core>
#include <random>

#include "pedi/model/trb_model.hpp"

namespace pedi::test {

class Sampler {
 public:
  explicit Sampler(unsigned seed) : rng_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  Eigen::VectorXd uniformVec(int n, double lo, double hi) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = uniform(lo, hi);
    return v;
  }

  /// A TRB state near stance: torso pose and wheel positions perturbed (legs stay well away
  /// from the |d| = |delta| singularity), any rates.
  Eigen::Matrix<double, 28, 1> trbState(const TrbParams& p) {
    using namespace trb;
    Eigen::Matrix<double, 28, 1> x = trbStandingState(p, uniform(-3.0, 3.0));
    x.segment<3>(kTorsoPos) += uniformVec(3, -0.3, 0.3);
    x.segment<3>(kTorsoEuler) += Eigen::Vector3d(uniform(-0.5, 0.5), uniform(-0.6, 0.6), 0.0);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(x(5), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(x(4), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(x(3), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector3d w = p.wheel_centre_stance_B[i] + uniformVec(3, -0.12, 0.12);
      x.segment<3>(wheelPos(i)) = x.segment<3>(kTorsoPos) + R * w;
      x(wheelAngle(i)) = uniform(-10.0, 10.0);
    }
    x.tail<14>() = uniformVec(14, -2.0, 2.0);
    return x;
  }
  Eigen::Matrix<double, 14, 1> trbInput() {
    Eigen::Matrix<double, 14, 1> u = uniformVec(14, -80.0, 80.0);
    u(trb::wheelTorque(0)) = uniform(-20, 20);
    u(trb::wheelTorque(1)) = uniform(-20, 20);
    u(trb::grf(0) + 2) = uniform(0, 200);
    u(trb::grf(1) + 2) = uniform(0, 200);
    return u;
  }
  /// Any generated function's input vector of `size`, interpreted by the function's name.
  Eigen::VectorXd forFunction(const std::string& name, int arg, int size, const TrbParams& p) {
    const bool trb3d = name.rfind("trb_", 0) == 0, trbo = name.rfind("trbo1d_", 0) == 0;
    if (arg == 0 && (trb3d || trbo)) {
      const auto x = trbState(p);
      if (trb3d) return x;
      Eigen::VectorXd y(30);
      y << x.head<14>(), uniform(-1, 1), x.tail<14>(), uniform(-1, 1);
      return y;
    }
    if (arg == 1 && (trb3d || trbo)) {
      const auto u = trbInput();
      if (trb3d) return u;
      Eigen::VectorXd v(15);
      v << u, uniform(-30, 30);
      return v;
    }
    return uniformVec(size, -2.0, 2.0);
  }

 private:
  std::mt19937 rng_;
};

}  // namespace pedi::test
