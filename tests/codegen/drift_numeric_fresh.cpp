// Compiled against a fresh generation in namespace pedi::generated_fresh (see drift_check.py).
#include <cstring>

#include "pedi/generated/registry.hpp"

bool freshEval(const char* name, const double* const* in, double* const* out) {
  using namespace pedi::generated_fresh;
  for (int i = 0; i < kNumGeneratedFunctions; ++i)
    if (std::strcmp(kGeneratedFunctions[i].name, name) == 0) {
      kGeneratedFunctions[i].eval(in, out);
      return true;
    }
  return false;
}
