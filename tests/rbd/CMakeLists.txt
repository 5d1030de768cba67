# Rigid-body model tests. The MuJoCo cross-checks need the simulator package (PEDI_BUILD_SIM).
pedi_add_gtest(test_rbd_model SOURCES test_rbd_model.cpp LIBS pedi_test_alloc)

if(TARGET mujoco::mujoco)
  # Debian's libmujoco-dev 2.2.2 exports /usr/include/libqhull_r/ as an include directory of
  # mujoco::mujoco; without libqhull-dev that path is missing and CMake refuses to generate.
  # Link the same library through a local target that keeps only the existing directories.
  if(NOT TARGET pedi_rbd_mujoco)
    get_target_property(_pedi_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
    get_target_property(_pedi_mj_lib mujoco::mujoco LOCATION)
    set(_pedi_mj_inc_ok "")
    foreach(_d IN LISTS _pedi_mj_inc)
      if(EXISTS "${_d}")
        list(APPEND _pedi_mj_inc_ok "${_d}")
      endif()
    endforeach()
    add_library(pedi_rbd_mujoco INTERFACE)
    target_include_directories(pedi_rbd_mujoco INTERFACE ${_pedi_mj_inc_ok})
    target_link_libraries(pedi_rbd_mujoco INTERFACE ${_pedi_mj_lib})
  endif()
  pedi_add_gtest(test_rbd_vs_mujoco SOURCES test_rbd_vs_mujoco.cpp LIBS pedi_rbd_mujoco)
else()
  message(STATUS "tests/rbd: MuJoCo not found, skipping test_rbd_vs_mujoco")
endif()
