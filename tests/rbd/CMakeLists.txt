# Rigid-body model tests. The MuJoCo cross-checks are built when MuJoCo is installed.
pedi_add_gtest(test_rbd_model SOURCES test_rbd_model.cpp LIBS pedi_test_alloc)

pedi_find_mujoco()
if(TARGET mujoco::mujoco)
  pedi_add_gtest(test_rbd_vs_mujoco SOURCES test_rbd_vs_mujoco.cpp LIBS mujoco::mujoco)
else()
  message(STATUS "tests/rbd: MuJoCo not found, skipping test_rbd_vs_mujoco")
endif()
