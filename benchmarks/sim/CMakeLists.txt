# The whole closed loop (MuJoCo + state + WBC + NMPC) in simulated seconds per wall second.
# Run pinned to one core, e.g.
#   taskset -c 1 ./bench_closed_loop --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
if(TARGET pedipulation::sim)
  pedi_add_benchmark(bench_closed_loop SOURCES bench_closed_loop.cpp LIBS pedipulation::sim)
endif()
