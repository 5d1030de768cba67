// A fixed sequence of NMPC calls for instruction-count comparisons (valgrind's callgrind), which
// a loaded machine does not disturb as it does wall-clock medians: per instance of
// tests/nmpc/nmpc_instances.hpp one cold solve, 8 warm solves of the perfect-model closed loop
// of bench_nmpc (+0.01 m/s push per step) and 8 real-time iterations. See docs/benchmarks.md.
#include <cstdio>

#include "nmpc/nmpc_instances.hpp"
#include "pedi/nmpc/nmpc.hpp"

using namespace pedi;
using namespace pedi::nmpc_test;

int main() {
  int not_ok = 0, calls = 0;
  for (Instance inst : kAllInstances) {
    Nmpc nmpc(TrbParams::tron1(), baseConfig(inst));
    InstanceSetup s;
    fill(inst, nmpc, s);
    not_ok += !nmpc.solve(s.x0, s.ref, s.schedule).ok();
    ++calls;
    for (int k = 0; k < 8; ++k, ++calls) {
      s.x0 = nmpc.solution().x[1];
      s.x0[trb::kVel + trb::kTorsoPos] += 0.01;
      s.schedule.shift();
      not_ok += !nmpc.solve(s.x0, s.ref, s.schedule).ok();
    }
    for (int k = 0; k < 8; ++k, ++calls) {
      s.x0 = nmpc.solution().x[1];
      s.schedule.shift();
      nmpc.prepare(s.ref, s.schedule);
      not_ok += !nmpc.feedback(s.x0).ok();
    }
  }
  std::printf("%d NMPC calls, %d not ok()\n", calls, not_ok);
  return not_ok == 0 ? 0 : 1;
}
