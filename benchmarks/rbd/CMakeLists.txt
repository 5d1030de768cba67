pedi_add_benchmark(bench_rbd SOURCES bench_rbd.cpp)
