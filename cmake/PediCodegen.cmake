# Which Python runs codegen/ matters: SymPy's output can differ between versions, so the
# committed files record the SymPy version that made them (include/pedi/generated/codegen_info.hpp)
# and we default to the interpreter whose SymPy matches. On Debian that is /usr/bin/python3 with
# python3-sympy; a pyenv `python3` on PATH may carry another SymPy.
set(_pedi_info ${CMAKE_CURRENT_SOURCE_DIR}/include/pedi/generated/codegen_info.hpp)
set(PEDI_COMMITTED_SYMPY "")
if(EXISTS ${_pedi_info})
  file(STRINGS ${_pedi_info} _line REGEX "kSympyVersion")
  string(REGEX MATCH "\"([0-9.]+)\"" _m "${_line}")
  set(PEDI_COMMITTED_SYMPY "${CMAKE_MATCH_1}")
endif()

if(NOT PEDI_CODEGEN_PYTHON)
  set(_candidates /usr/bin/python3)
  find_program(_pedi_path_python python3 NO_CACHE)
  if(_pedi_path_python)
    list(APPEND _candidates ${_pedi_path_python})
  endif()
  set(_chosen "")
  set(_fallback "")
  foreach(_py ${_candidates})
    if(EXISTS ${_py})
      execute_process(COMMAND ${_py} -c "import sympy; print(sympy.__version__)"
        OUTPUT_VARIABLE _ver OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc ERROR_QUIET)
      if(_rc EQUAL 0)
        if(NOT _fallback)
          set(_fallback ${_py})
        endif()
        if(_ver STREQUAL PEDI_COMMITTED_SYMPY AND NOT _chosen)
          set(_chosen ${_py})
        endif()
      endif()
    endif()
  endforeach()
  if(NOT _chosen)
    set(_chosen ${_fallback})
  endif()
  set(PEDI_CODEGEN_PYTHON "${_chosen}" CACHE FILEPATH
      "Python interpreter (with SymPy) that runs codegen/; empty when none was found")
endif()

if(PEDI_CODEGEN_PYTHON)
  message(STATUS "pedipulation codegen: ${PEDI_CODEGEN_PYTHON} (committed files: SymPy ${PEDI_COMMITTED_SYMPY})")
  add_custom_target(codegen
    COMMAND ${PEDI_CODEGEN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/codegen/generate.py
            --out ${CMAKE_CURRENT_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Regenerating src/generated and include/pedi/generated with SymPy"
    VERBATIM)
else()
  message(STATUS "pedipulation codegen: no Python with SymPy found; `codegen` target disabled")
endif()
