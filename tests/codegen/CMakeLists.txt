# Drift test: the committed src/generated + include/pedi/generated must equal a fresh generation.
if(PEDI_CODEGEN_PYTHON)
  add_test(NAME codegen_drift
    COMMAND ${PEDI_CODEGEN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/drift_check.py
            --repo ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/drift
            --cxx ${CMAKE_CXX_COMPILER} --eigen ${EIGEN3_INCLUDE_DIR}
            --lib $<TARGET_FILE:pedipulation>)
else()
  add_test(NAME codegen_drift COMMAND sh -c
    "echo 'SKIPPED: no Python with SymPy found (set PEDI_CODEGEN_PYTHON or install python3-sympy)'; exit 77")
endif()
set_tests_properties(codegen_drift PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
