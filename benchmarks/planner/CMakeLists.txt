# One benchmark binary per bench_*.cpp (each planner has its own file). Run pinned:
#   taskset -c 1 ./bench_<name> --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
file(GLOB _pedi_planner_benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(_src ${_pedi_planner_benches})
  get_filename_component(_name ${_src} NAME_WE)
  pedi_add_benchmark(${_name} SOURCES ${_src})
endforeach()
