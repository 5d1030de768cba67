// Every generated Jacobian (all models, all functions, the Euler steps) against central finite
// differences of its own value function, at 100+ random states and inputs.
#include <gtest/gtest.h>

#include <vector>

#include "pedi/generated/registry.hpp"
#include "sampling.hpp"

namespace {

using pedi::generated::GeneratedFunction;
using pedi::generated::kGeneratedFunctions;
using pedi::generated::kNumGeneratedFunctions;

struct Args {
  std::vector<Eigen::VectorXd> in;
  std::vector<const double*> ptrs() const {
    std::vector<const double*> p;
    for (const auto& v : in) p.push_back(v.data());
    return p;
  }
};

Eigen::VectorXd evalPrimal(const GeneratedFunction& f, const Args& a) {
  Eigen::VectorXd out(f.output_sizes[0]);
  double* o[1] = {out.data()};
  const auto in = a.ptrs();
  f.eval(in.data(), o);
  return out;
}

class GeneratedJacobian : public ::testing::TestWithParam<int> {};

TEST_P(GeneratedJacobian, MatchesCentralDifferences) {
  const GeneratedFunction& jf = kGeneratedFunctions[GetParam()];
  const GeneratedFunction& pf = kGeneratedFunctions[jf.primal];
  const std::string name = jf.name;
  pedi::TrbParams params = pedi::TrbParams::tron1();
  params.terrain_normal_W =
      Eigen::Vector3d(0.1, -0.2, 1.0).normalized();  // exercise tilted terrain
  params.object_axis_W = Eigen::Vector3d(0.6, 0.8, 0.0);
  params.wheel_on_object = {true, true};
  Eigen::VectorXd p(pedi::generated::kNumParams);
  params.toArray(p.data());
  pedi::test::Sampler s(1234 + GetParam());
  const bool is_step = name.find("_step") != std::string::npos;
  double worst = 0.0;
  const int kPoints = 100;
  for (int trial = 0; trial < kPoints; ++trial) {
    Args a;
    for (int k = 0; k < jf.num_inputs; ++k) {
      const int n = jf.input_sizes[k];
      if (is_step && k == 2) {
        a.in.push_back(p);
      } else if (is_step && k == 3) {
        a.in.push_back(Eigen::VectorXd::Constant(1, s.uniform(0.005, 0.05)));
      } else if (!is_step && k == jf.num_inputs - 1) {
        a.in.push_back(p);
      } else {
        a.in.push_back(s.forFunction(name, k, n, params));
      }
    }
    std::vector<Eigen::VectorXd> outs;
    std::vector<double*> optr;
    for (int k = 0; k < jf.num_outputs; ++k) {
      outs.emplace_back(jf.output_sizes[k]);
      optr.push_back(outs.back().data());
    }
    const auto in = a.ptrs();
    jf.eval(in.data(), optr.data());
    const Eigen::VectorXd f0 = evalPrimal(pf, a);
    ASSERT_LE((outs[0] - f0).cwiseAbs().maxCoeff(), 1e-12 * (1 + f0.cwiseAbs().maxCoeff()))
        << name << ": value of the Jacobian function differs from the value function";
    const int m = jf.output_sizes[0];
    for (int k = 1; k < jf.num_outputs; ++k) {
      const int wrt = jf.jac_wrt[k - 1];
      const int n = jf.input_sizes[wrt];
      Eigen::Map<const Eigen::MatrixXd> J(outs[k].data(), m, n);
      for (int j = 0; j < n; ++j) {
        Args ap = a, am = a;
        const double h = 1e-6 * std::max(1.0, std::abs(a.in[wrt](j)));
        ap.in[wrt](j) += h;
        am.in[wrt](j) -= h;
        const Eigen::VectorXd fd = (evalPrimal(pf, ap) - evalPrimal(pf, am)) / (2 * h);
        for (int i = 0; i < m; ++i) {
          const double err = std::abs(J(i, j) - fd(i)) / std::max(1.0, std::abs(fd(i)));
          worst = std::max(worst, err);
          ASSERT_LE(err, 1e-6) << name << " d out[" << i << "]/d in" << wrt << "[" << j
                               << "]: exact " << J(i, j) << " vs FD " << fd(i) << " (trial "
                               << trial << ")";
        }
      }
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

std::vector<int> jacobianFunctions() {
  std::vector<int> ids;
  for (int i = 0; i < kNumGeneratedFunctions; ++i)
    if (kGeneratedFunctions[i].primal >= 0) ids.push_back(i);
  return ids;
}

INSTANTIATE_TEST_SUITE_P(AllGenerated, GeneratedJacobian, ::testing::ValuesIn(jacobianFunctions()),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string(kGeneratedFunctions[info.param].name);
                         });

TEST(GeneratedRegistry, CoversEveryModelAndJacobian) {
  int jac = 0;
  for (int i = 0; i < kNumGeneratedFunctions; ++i) jac += kGeneratedFunctions[i].primal >= 0;
  // 4 models x (qdd + step) + 3 contact functions x 2 wheeled models with Jacobians each.
  EXPECT_EQ(jac, 4 * 2 + 2 * 3);
}

}  // namespace
