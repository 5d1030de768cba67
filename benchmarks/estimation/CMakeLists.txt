# State estimator step time (Google Benchmark). Run pinned, e.g.
#   taskset -c 1 ./bench_estimator --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
pedi_add_benchmark(bench_estimator SOURCES bench_estimator.cpp)
