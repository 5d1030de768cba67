find_package(GTest REQUIRED)
include(GoogleTest)

# pedi_add_gtest(<name> SOURCES <files...> [LIBS <targets...>] [PROPERTIES <name value>...])
# One executable per suite; each TEST() is registered with CTest individually, with PROPERTIES
# (e.g. RESOURCE_LOCK) on each.
function(pedi_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pedipulation::pedipulation GTest::gtest GTest::gtest_main
                                        ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE PEDI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(ARG_PROPERTIES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST
                         PROPERTIES ${ARG_PROPERTIES})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST)
  endif()
endfunction()

# Heap-allocation counter for the "no allocation in the control loop" tests.
add_library(pedi_test_alloc STATIC common/alloc_counter.cpp)
target_include_directories(pedi_test_alloc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

file(GLOB _pedi_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _pedi_test_dirs)
foreach(_d ${_pedi_test_dirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
