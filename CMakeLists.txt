cmake_minimum_required(VERSION 3.16)
project(pedipulation VERSION 0.1.0 LANGUAGES CXX)

# ---- options -------------------------------------------------------------------------------
option(PEDI_BUILD_TESTS "Build the GoogleTest suites (CTest)" ON)
option(PEDI_BUILD_EXAMPLES "Build the example programs" ON)
option(PEDI_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(PEDI_NATIVE "Compile with -march=native (benchmarks print whether it was on)" OFF)
option(PEDI_WARNINGS_AS_ERRORS "Treat -Wall -Wextra warnings as errors (CI turns this on)" OFF)
option(PEDI_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PEDI_WITH_LIMXSDK "Build the Tron1 SDK binding (pedipulation::tron1_sdk) when limxsdk-lowlevel is found" ON)
# PEDI_BUILD_SIM (the MuJoCo harness) is defined below, once MuJoCo has been looked for.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_program(PEDI_CCACHE ccache)
if(PEDI_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PEDI_CCACHE})
endif()

add_compile_options(-Wall -Wextra)
if(PEDI_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()
if(PEDI_NATIVE)
  # GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 intrinsics.
  add_compile_options(-march=native -Wno-maybe-uninitialized)
endif()
if(PEDI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(PediDependencies)
include(PediMujoco)
# The MuJoCo harness is built by default when MuJoCo is installed; asking for it without MuJoCo
# is an error (below).
pedi_find_mujoco()
if(TARGET mujoco::mujoco)
  set(_pedi_sim_default ON)
else()
  set(_pedi_sim_default OFF)
endif()
option(PEDI_BUILD_SIM "Build the MuJoCo simulation harness (pedipulation::sim)" ${_pedi_sim_default})

# ---- the library ---------------------------------------------------------------------------
# Every .cpp under src/ except the MuJoCo harness (src/sim), the Tron1 SDK binding
# (src/hw/tron1/sdk) and the LCM transport (src/transport/lcm) is part of pedipulation.
file(GLOB_RECURSE PEDI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER PEDI_SOURCES EXCLUDE REGEX "/src/sim/")
list(FILTER PEDI_SOURCES EXCLUDE REGEX "/src/hw/tron1/sdk/")
list(FILTER PEDI_SOURCES EXCLUDE REGEX "/src/transport/lcm/")
add_library(pedipulation SHARED ${PEDI_SOURCES})
add_library(pedipulation::pedipulation ALIAS pedipulation)
set_target_properties(pedipulation PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
                                              EXPORT_NAME pedipulation)
# The public headers are C++17: a consumer gets the standard with the target (clang 14 defaults
# to C++14).
target_compile_features(pedipulation PUBLIC cxx_std_17)
target_include_directories(pedipulation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# internal headers shared by the sources (src/common/)
target_include_directories(pedipulation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Public headers need Eigen only; every other dependency stays behind the shared library.
target_link_libraries(pedipulation
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::IPOPT NLopt::nlopt urdfdom::urdfdom_model tinyxml2::tinyxml2 yaml-cpp
          Threads::Threads)
# Generated straight-line code: no errno from sqrt (its inputs are positive by construction).
file(GLOB PEDI_GENERATED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/generated/*.cpp)
set_source_files_properties(${PEDI_GENERATED_SOURCES} PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
target_compile_definitions(pedipulation PRIVATE PEDI_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(PEDI_BUILD_SIM)
  if(NOT TARGET mujoco::mujoco)
    message(FATAL_ERROR "PEDI_BUILD_SIM is ON but MuJoCo >= 2.2 was not found (Debian: "
                        "libmujoco-dev, installed by scripts/install_deps.sh). Install it, point "
                        "CMAKE_PREFIX_PATH at it, or configure with -DPEDI_BUILD_SIM=OFF.")
  endif()
  file(GLOB_RECURSE PEDI_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/*.cpp)
  if(PEDI_SIM_SOURCES)
    add_library(pedipulation_sim SHARED ${PEDI_SIM_SOURCES})
    add_library(pedipulation::sim ALIAS pedipulation_sim)
    target_link_libraries(pedipulation_sim PUBLIC pedipulation mujoco::mujoco)
    target_compile_definitions(pedipulation_sim PUBLIC
      PEDI_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
      PRIVATE PEDI_SIM_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/src/sim")
    # Off-screen rendering (OffscreenRenderer) needs an EGL library; without one the renderer
    # reports itself unavailable. MuJoCo loads the OpenGL functions itself, so no libGL.
    pkg_check_modules(PEDI_EGL QUIET IMPORTED_TARGET egl)  # libegl-dev
    if(PEDI_EGL_FOUND)
      target_link_libraries(pedipulation_sim PRIVATE PkgConfig::PEDI_EGL)
      target_compile_definitions(pedipulation_sim PRIVATE PEDI_HAVE_EGL)
    else()
      message(STATUS "pedipulation::sim: no EGL (libegl-dev), off-screen rendering unavailable")
    endif()
  endif()
endif()

# ---- Tron1 SDK binding (docs/hardware.md) ---------------------------------------------------
include(PediLimxSdk)

# ---- LCM transport (docs/transport.md) ------------------------------------------------------
include(PediLcm)

# ---- code generation -----------------------------------------------------------------------
include(PediCodegen)

# ---- install / package -----------------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS pedipulation EXPORT pedipulationTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/pedi DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  PATTERN "sim" EXCLUDE)
set(PEDI_INSTALL_MODELSDIR ${CMAKE_INSTALL_DATADIR}/pedipulation/models)
install(DIRECTORY models/ DESTINATION ${PEDI_INSTALL_MODELSDIR} PATTERN "__pycache__" EXCLUDE)
install(EXPORT pedipulationTargets NAMESPACE pedipulation::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pedipulation)
configure_package_config_file(cmake/pedipulationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pedipulationConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pedipulation
  PATH_VARS PEDI_INSTALL_MODELSDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pedipulationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pedipulationConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/pedipulationConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pedipulation)

# ---- tests, examples, benchmarks ------------------------------------------------------------
# Each folder holds one CMakeLists.txt per area (tests/model, tests/rbd, ...), so that areas can
# grow independently; the folder-level file only defines the helper functions and includes them.
if(PEDI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PEDI_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PEDI_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
