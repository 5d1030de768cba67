# Installs the library into a scratch prefix and builds + runs a separate consumer project
# against it with find_package(pedipulation CONFIG REQUIRED).
# A sanitizer build's library needs the consumer instrumented the same way.
set(_pedi_consumer_flags "")
if(PEDI_SANITIZE)
  set(_pedi_consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DCXX=${CMAKE_CXX_COMPILER}
          "-DCONSUMER_FLAGS=${_pedi_consumer_flags}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
