#pragma once
// Adds the facts a reader of a benchmark table needs: CPU model, -march=native, build type.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

namespace pedi::bench {

inline std::string cpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

inline void addContext() {
  benchmark::AddCustomContext("cpu_model", cpuModel());
#if PEDI_NATIVE_BUILD
  benchmark::AddCustomContext("march_native", "on");
#else
  benchmark::AddCustomContext("march_native", "off");
#endif
}

}  // namespace pedi::bench

/// BENCHMARK_MAIN with the context above.
#define PEDI_BENCHMARK_MAIN()                                         \
  int main(int argc, char** argv) {                                   \
    pedi::bench::addContext();                                        \
    benchmark::Initialize(&argc, argv);                               \
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1; \
    benchmark::RunSpecifiedBenchmarks();                              \
    benchmark::Shutdown();                                            \
    return 0;                                                         \
  }
