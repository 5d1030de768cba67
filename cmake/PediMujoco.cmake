# pedi_find_mujoco(): finds MuJoCo >= 2.2 (Debian: libmujoco-dev) for the targets that use it
# (the simulation harness, the tests and the benchmark that compare against MuJoCo) and makes
# mujoco::mujoco visible to the whole project. Without MuJoCo it defines nothing; callers test
# `if(TARGET mujoco::mujoco)`. The library itself never needs MuJoCo.
function(pedi_find_mujoco)
  if(TARGET mujoco::mujoco)
    return()
  endif()
  find_package(mujoco 2.2 CONFIG QUIET)
  if(NOT TARGET mujoco::mujoco)
    return()
  endif()
  # Debian's libmujoco-dev 2.2.2 exports /usr/include/libqhull_r/ as an include directory of
  # mujoco::mujoco, which exists only with libqhull-dev; CMake refuses to generate targets that
  # name a missing include directory, so keep only the directories that exist.
  get_target_property(_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_inc_ok "")
  foreach(_d IN LISTS _inc)
    if(EXISTS "${_d}")
      list(APPEND _inc_ok "${_d}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_inc_ok}"
                                                  IMPORTED_GLOBAL TRUE)
  message(STATUS "pedipulation: MuJoCo ${mujoco_VERSION} found")
endfunction()
