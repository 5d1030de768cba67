# Rigid-body model tests. The MuJoCo cross-checks are built when MuJoCo is installed.
pedi_add_gtest(test_rbd_model SOURCES test_rbd_model.cpp LIBS pedi_test_alloc)
pedi_add_gtest(test_urdf_hostile_input SOURCES test_urdf_hostile_input.cpp)
find_package(console_bridge REQUIRED CONFIG)  # libconsole-bridge-dev (urdfdom's logger)
pedi_add_gtest(test_urdf_threads SOURCES test_urdf_threads.cpp
               LIBS console_bridge::console_bridge Threads::Threads)

# The loader's own sources with a sanitizer, as small separate executables (clang build only, so
# that CI builds them once): the two-thread test under AddressSanitizer and ThreadSanitizer.
# urdfdom, console_bridge and TinyXML are not instrumented: TSan sees the loader's accesses and
# the locks it takes, not races inside those libraries between two of their own calls.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(_pedi_urdf_loader_sources ${PROJECT_SOURCE_DIR}/src/rbd/robot_model.cpp
                                ${PROJECT_SOURCE_DIR}/src/rbd/urdf_document_checks.cpp
                                ${PROJECT_SOURCE_DIR}/src/rbd/urdfdom_parse.cpp)
  foreach(_san address thread)
    set(_t test_urdf_threads_${_san})
    add_executable(${_t} test_urdf_threads.cpp ${_pedi_urdf_loader_sources})
    target_include_directories(${_t} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
    target_compile_options(${_t} PRIVATE -fsanitize=${_san} -fno-omit-frame-pointer -g)
    target_link_options(${_t} PRIVATE -fsanitize=${_san})
    target_link_libraries(${_t} PRIVATE GTest::gtest GTest::gtest_main Eigen3::Eigen
                          urdfdom::urdfdom_model tinyxml2::tinyxml2 console_bridge::console_bridge
                          Threads::Threads)
    add_test(NAME urdf_threads_${_san} COMMAND ${_t})
    set_tests_properties(urdf_threads_${_san} PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=detect_stack_use_after_return=1:detect_leaks=1;TSAN_OPTIONS=halt_on_error=1")
  endforeach()
endif()

pedi_find_mujoco()
if(TARGET mujoco::mujoco)
  pedi_add_gtest(test_rbd_vs_mujoco SOURCES test_rbd_vs_mujoco.cpp LIBS mujoco::mujoco)
else()
  message(STATUS "tests/rbd: MuJoCo not found, skipping test_rbd_vs_mujoco")
endif()
