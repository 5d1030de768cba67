# NMPC timings. Run pinned, e.g.
#   taskset -c 1 ./bench_nmpc --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
pedi_add_benchmark(bench_nmpc SOURCES bench_nmpc.cpp)
# A fixed call sequence for instruction counts under callgrind (docs/benchmarks.md).
pedi_add_benchmark(nmpc_fixed_calls SOURCES nmpc_fixed_calls.cpp)
