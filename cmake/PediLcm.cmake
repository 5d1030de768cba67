# The LCM transport (src/transport/lcm, docs/transport.md): built as pedipulation::lcm when
# PEDI_WITH_LCM is ON and LCM (Debian: liblcm-dev for the library, liblcm-bin for lcm-gen) is
# found. The message types are the .lcm files under lcm/; their C++ is generated at build time
# by `lcm-gen --cpp` and used only inside the library (the public headers do not include it).
# Debian's lcm.pc requires glib's .pc files, which liblcm-dev does not pull in, so the library
# is looked for directly.
include(GNUInstallDirs)  # install dirs for pedipulation_lcm
option(PEDI_WITH_LCM "Build the LCM transport (pedipulation::lcm) when LCM is found" ON)
if(PEDI_WITH_LCM)
  find_path(LCM_INCLUDE_DIR lcm/lcm.h)
  find_library(LCM_LIBRARY NAMES lcm)
  find_program(LCM_GEN lcm-gen)
  if(LCM_INCLUDE_DIR AND LCM_LIBRARY AND LCM_GEN)
    file(GLOB PEDI_LCM_TYPES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lcm/*.lcm)
    set(PEDI_LCM_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/lcm)
    set(PEDI_LCM_HEADERS "")
    foreach(_t ${PEDI_LCM_TYPES})
      get_filename_component(_name ${_t} NAME_WE)
      list(APPEND PEDI_LCM_HEADERS ${PEDI_LCM_GEN_DIR}/pedi_lcm/${_name}.hpp)
    endforeach()
    add_custom_command(OUTPUT ${PEDI_LCM_HEADERS}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PEDI_LCM_GEN_DIR}
      COMMAND ${LCM_GEN} --cpp --cpp-hpath ${PEDI_LCM_GEN_DIR} ${PEDI_LCM_TYPES}
      DEPENDS ${PEDI_LCM_TYPES}
      COMMENT "lcm-gen --cpp: ${PEDI_LCM_TYPES}")
    add_custom_target(pedipulation_lcm_types DEPENDS ${PEDI_LCM_HEADERS})
    file(GLOB_RECURSE PEDI_LCM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/transport/lcm/*.cpp)
    add_library(pedipulation_lcm SHARED ${PEDI_LCM_SOURCES})
    add_library(pedipulation::lcm ALIAS pedipulation_lcm)
    add_dependencies(pedipulation_lcm pedipulation_lcm_types)
    target_include_directories(pedipulation_lcm PRIVATE ${PEDI_LCM_GEN_DIR})
    target_include_directories(pedipulation_lcm SYSTEM PRIVATE ${LCM_INCLUDE_DIR})
    target_link_libraries(pedipulation_lcm PUBLIC pedipulation PRIVATE ${LCM_LIBRARY} Threads::Threads)
    set_target_properties(pedipulation_lcm PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
                                                      EXPORT_NAME lcm)
    install(TARGETS pedipulation_lcm EXPORT pedipulationTargets
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
      RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    message(STATUS "pedipulation: LCM found (${LCM_LIBRARY}), building pedipulation::lcm")
  else()
    message(STATUS "pedipulation: LCM not found (liblcm-dev, liblcm-bin), skipping pedipulation::lcm")
  endif()
else()
  message(STATUS "pedipulation: PEDI_WITH_LCM is OFF, skipping the LCM transport")
endif()
