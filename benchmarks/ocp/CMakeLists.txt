pedi_add_benchmark(bench_ocp SOURCES bench_ocp.cpp)
