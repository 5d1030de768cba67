pedi_add_benchmark(bench_model SOURCES bench_model.cpp)
