pedi_add_benchmark(bench_ocp SOURCES bench_ocp.cpp)
# the helper thread is internal to the solvers (src/solvers/)
pedi_add_benchmark(bench_helper_thread SOURCES bench_helper_thread.cpp)
target_include_directories(bench_helper_thread PRIVATE ${PROJECT_SOURCE_DIR}/src)
