# Finds the SuiteSparse libraries the project uses (Debian 12 ships no CMake config for them).
# Defines SuiteSparse::cholmod, SuiteSparse::umfpack, SuiteSparse::ldl and SuiteSparse::amd.
find_path(SuiteSparse_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
set(_pedi_ss_found TRUE)
foreach(_lib cholmod umfpack ldl amd colamd suitesparseconfig)
  string(TOUPPER ${_lib} _LIB)
  find_library(SuiteSparse_${_LIB}_LIBRARY NAMES ${_lib})
  if(SuiteSparse_${_LIB}_LIBRARY AND NOT TARGET SuiteSparse::${_lib})
    add_library(SuiteSparse::${_lib} UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::${_lib} PROPERTIES
      IMPORTED_LOCATION ${SuiteSparse_${_LIB}_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES ${SuiteSparse_INCLUDE_DIR})
  elseif(NOT SuiteSparse_${_LIB}_LIBRARY)
    set(_pedi_ss_found FALSE)
  endif()
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparseLibs REQUIRED_VARS SuiteSparse_INCLUDE_DIR
  SuiteSparse_CHOLMOD_LIBRARY SuiteSparse_UMFPACK_LIBRARY SuiteSparse_LDL_LIBRARY)
