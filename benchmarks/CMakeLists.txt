find_package(benchmark REQUIRED)

# pedi_add_benchmark(<name> SOURCES <files...> [LIBS <targets...>])
function(pedi_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pedipulation::pedipulation benchmark::benchmark ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE PEDI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             PEDI_NATIVE_BUILD=$<BOOL:${PEDI_NATIVE}>)
endfunction()

file(GLOB _pedi_bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _pedi_bench_dirs)
foreach(_d ${_pedi_bench_dirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
