# libFuzzer targets (clang build only): the URDF loader and the YAML config loaders, their own
# sources compiled with -fsanitize=fuzzer,address,undefined so that the library's code is
# instrumented (urdfdom, TinyXML, yaml-cpp are not). CTest runs each briefly from the corpus in
# tests/corpus; docs/robustness.md gives the command for a longer run.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()
set(PEDI_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under CTest")
set(_pedi_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer
                     -fno-sanitize-recover=undefined -g)

function(pedi_add_fuzzer name corpus)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;ENV" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${_pedi_fuzz_flags})
  target_link_options(${name} PRIVATE ${_pedi_fuzz_flags})
  target_link_libraries(${name} PRIVATE Eigen3::Eigen ${ARG_LIBS})
  # New inputs go to a scratch folder in the build tree; the committed corpus is only read.
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
  file(MAKE_DIRECTORY ${_work})
  add_test(NAME ${name}
    COMMAND ${name} -max_total_time=${PEDI_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
            -print_final_stats=1 ${_work} ${corpus})
  if(ARG_ENV)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${ARG_ENV}")
  endif()
endfunction()

pedi_add_fuzzer(fuzz_urdf ${PROJECT_SOURCE_DIR}/tests/corpus/urdf
  SOURCES ${PROJECT_SOURCE_DIR}/src/rbd/robot_model.cpp
          ${PROJECT_SOURCE_DIR}/src/rbd/urdf_document_checks.cpp
          ${PROJECT_SOURCE_DIR}/src/rbd/urdfdom_parse.cpp
  LIBS urdfdom::urdfdom_model tinyxml2::tinyxml2)
# The config sources are instrumented here; what they call elsewhere comes from the library.
pedi_add_fuzzer(fuzz_yaml_config ${PROJECT_SOURCE_DIR}/tests/corpus/yaml
  SOURCES ${PROJECT_SOURCE_DIR}/src/common/yaml_reader.cpp
          ${PROJECT_SOURCE_DIR}/src/nmpc/nmpc_config.cpp
          ${PROJECT_SOURCE_DIR}/src/wbc/wbc_config.cpp
  LIBS pedipulation::pedipulation yaml-cpp)
