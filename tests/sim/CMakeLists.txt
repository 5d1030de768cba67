# Closed-loop tests: the locomotion controller on the MuJoCo robot (pedipulation::sim).
if(TARGET pedipulation::sim)
  pedi_add_gtest(test_closed_loop SOURCES test_closed_loop.cpp LIBS pedipulation::sim)
else()
  message(STATUS "tests/sim: pedipulation::sim not built (MuJoCo missing), skipping test_closed_loop")
endif()
