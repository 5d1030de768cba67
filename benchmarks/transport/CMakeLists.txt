# Transport costs per message (Google Benchmark). Run pinned, e.g.
#   taskset -c 1 ./bench_transport --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
# (the tcpq rows need the hub's thread: taskset -c 0,1)
if(TARGET pedipulation::lcm)
  pedi_add_benchmark(bench_transport SOURCES bench_transport.cpp LIBS pedipulation::lcm)
else()
  pedi_add_benchmark(bench_transport SOURCES bench_transport.cpp)
endif()
if(TARGET pedipulation::lcm)
  target_compile_definitions(bench_transport PRIVATE PEDI_HAVE_LCM=1)
endif()
