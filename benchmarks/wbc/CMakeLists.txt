# WBC and dense-QP timings (Google Benchmark). Run pinned, e.g.
#   taskset -c 1 ./bench_wbc --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
pedi_add_benchmark(bench_wbc SOURCES bench_wbc.cpp)
