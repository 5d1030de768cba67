// Committed generated code (in libpedipulation) vs a fresh generation, at random points.
#include <cstdio>
#include <vector>

#include "model/sampling.hpp"
#include "pedi/generated/registry.hpp"

bool freshEval(const char* name, const double* const* in, double* const* out);

int main() {
  using namespace pedi::generated;
  const pedi::TrbParams params = pedi::TrbParams::tron1();
  std::vector<double> p(kNumParams);
  params.toArray(p.data());
  pedi::test::Sampler s(99);
  int failures = 0;
  for (int f = 0; f < kNumGeneratedFunctions; ++f) {
    const GeneratedFunction& g = kGeneratedFunctions[f];
    const std::string name = g.name;
    const bool step = name.find("_step") != std::string::npos;
    double worst = 0.0;
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<Eigen::VectorXd> in;
      for (int k = 0; k < g.num_inputs; ++k) {
        if (k == g.param_input)
          in.emplace_back(Eigen::Map<const Eigen::VectorXd>(p.data(), kNumParams));
        else if (step && k == 3)
          in.emplace_back(Eigen::VectorXd::Constant(1, 0.02));
        else
          in.push_back(s.forFunction(name, k, g.input_sizes[k], params));
      }
      std::vector<const double*> ip;
      for (auto& v : in) ip.push_back(v.data());
      std::vector<Eigen::VectorXd> a, b;
      std::vector<double*> ap, bp;
      for (int k = 0; k < g.num_outputs; ++k) {
        a.emplace_back(Eigen::VectorXd::Zero(g.output_sizes[k]));
        b.emplace_back(Eigen::VectorXd::Zero(g.output_sizes[k]));
      }
      for (int k = 0; k < g.num_outputs; ++k) ap.push_back(a[k].data()), bp.push_back(b[k].data());
      g.eval(ip.data(), ap.data());
      if (!freshEval(g.name, ip.data(), bp.data())) {
        std::printf("DRIFT: %s exists only in the committed code\n", g.name);
        ++failures;
        break;
      }
      for (int k = 0; k < g.num_outputs; ++k)
        worst = std::max(
            worst, (a[k] - b[k]).cwiseAbs().maxCoeff() / std::max(1.0, a[k].cwiseAbs().maxCoeff()));
    }
    if (worst > 1e-12) {
      std::printf("DRIFT: %s differs numerically (max relative difference %.3e)\n", g.name, worst);
      ++failures;
    }
  }
  if (failures) {
    std::printf("FAILED: %d generated functions differ from a fresh generation\n", failures);
    return 1;
  }
  std::printf("OK: %d generated functions agree numerically with a fresh generation (<= 1e-12)\n",
              kNumGeneratedFunctions);
  return 0;
}
