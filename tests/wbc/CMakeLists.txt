# Whole-body controller tests. The MuJoCo inverse-dynamics cross-check is built when MuJoCo is
# installed.
pedi_add_gtest(test_wbc SOURCES test_wbc.cpp LIBS pedi_test_alloc)

pedi_find_mujoco()
if(TARGET mujoco::mujoco)
  pedi_add_gtest(test_wbc_vs_mujoco SOURCES test_wbc_vs_mujoco.cpp LIBS mujoco::mujoco)
else()
  message(STATUS "tests/wbc: MuJoCo not found, skipping test_wbc_vs_mujoco")
endif()
