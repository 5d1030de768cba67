# Whole-body controller tests. The MuJoCo inverse-dynamics cross-check needs the simulator
# package (found by the root CMakeLists when PEDI_BUILD_SIM is on).
pedi_add_gtest(test_wbc SOURCES test_wbc.cpp LIBS pedi_test_alloc)

if(TARGET mujoco::mujoco)
  pedi_add_gtest(test_wbc_vs_mujoco SOURCES test_wbc_vs_mujoco.cpp LIBS mujoco::mujoco)
else()
  message(STATUS "tests/wbc: MuJoCo not found, skipping test_wbc_vs_mujoco")
endif()
