# What the library itself links (Debian 12 packages, see scripts/install_deps.sh). Tests,
# benchmarks and the simulation harness find their own extra dependencies (GoogleTest, Google
# Benchmark, MuJoCo via PediMujoco.cmake), so a library-only build needs none of them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)           # libeigen3-dev (the only public one)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt) # coinor-libipopt-dev
find_package(NLopt REQUIRED CONFIG)                    # libnlopt-cxx-dev (planner cycle timing)
find_package(urdfdom REQUIRED CONFIG)                  # liburdfdom-dev
find_package(tinyxml2 REQUIRED CONFIG)                 # libtinyxml2-dev (URDF checks before urdfdom)
find_package(yaml-cpp REQUIRED CONFIG)                 # libyaml-cpp-dev
find_package(Threads REQUIRED)                         # the solvers' helper thread
if(NOT TARGET NLopt::nlopt AND TARGET NLopt::nlopt_cxx)
  add_library(NLopt::nlopt ALIAS NLopt::nlopt_cxx)
endif()
