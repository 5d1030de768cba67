# Whole-body controller tests. The MuJoCo inverse-dynamics cross-check needs the simulator
# package (found by the root CMakeLists when PEDI_BUILD_SIM is on).
pedi_add_gtest(test_wbc SOURCES test_wbc.cpp LIBS pedi_test_alloc)

if(TARGET mujoco::mujoco)
  # Debian's libmujoco-dev 2.2.2 exports /usr/include/libqhull_r/ as an include directory of
  # mujoco::mujoco; without libqhull-dev that path is missing and CMake refuses to generate.
  # Link the same library through a local target that keeps only the existing directories.
  if(NOT TARGET pedi_wbc_mujoco)
    get_target_property(_pedi_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
    get_target_property(_pedi_mj_lib mujoco::mujoco LOCATION)
    set(_pedi_mj_inc_ok "")
    foreach(_d IN LISTS _pedi_mj_inc)
      if(EXISTS "${_d}")
        list(APPEND _pedi_mj_inc_ok "${_d}")
      endif()
    endforeach()
    add_library(pedi_wbc_mujoco INTERFACE)
    target_include_directories(pedi_wbc_mujoco INTERFACE ${_pedi_mj_inc_ok})
    target_link_libraries(pedi_wbc_mujoco INTERFACE ${_pedi_mj_lib})
  endif()
  pedi_add_gtest(test_wbc_vs_mujoco SOURCES test_wbc_vs_mujoco.cpp LIBS pedi_wbc_mujoco)
else()
  message(STATUS "tests/wbc: MuJoCo not found, skipping test_wbc_vs_mujoco")
endif()
