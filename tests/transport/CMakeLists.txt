# Transports: the in-process link and the staleness rule (always), the LCM link, plan
# hand-over and TCP hub (memq:// and tcpq:// on 127.0.0.1 only) when pedipulation::lcm is built.
pedi_add_gtest(test_transport SOURCES test_in_process_link.cpp LIBS pedi_test_alloc Threads::Threads)
if(TARGET pedipulation::lcm)
  pedi_add_gtest(test_lcm_link SOURCES test_lcm_link.cpp LIBS pedipulation::lcm pedi_test_alloc
                                                              ${LCM_LIBRARY})
  target_include_directories(test_lcm_link SYSTEM PRIVATE ${LCM_INCLUDE_DIR})
else()
  message(STATUS "tests/transport: pedipulation::lcm not built, skipping test_lcm_link")
endif()
