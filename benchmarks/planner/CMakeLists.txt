# Scooting planner solve times (Ipopt; exact Hessian vs limited-memory quasi-Newton). Run pinned:
#   taskset -c 1 ./bench_planner --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
pedi_add_benchmark(bench_planner SOURCES bench_planner.cpp)
