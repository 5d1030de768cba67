# The real-time runner: its clocks, histograms, schedule and signals (always); the whole
# controller in wall-clock time against the MuJoCo robot through the in-process link when
# pedipulation::sim is built.
pedi_add_gtest(test_runtime SOURCES test_runtime_parts.cpp LIBS pedi_test_alloc Threads::Threads)
if(TARGET pedipulation::sim)
  pedi_add_gtest(test_realtime_sim SOURCES test_realtime_sim.cpp LIBS pedipulation::sim
                                                                      pedi_test_alloc)
else()
  message(STATUS "tests/runtime: pedipulation::sim not built (MuJoCo missing), skipping test_realtime_sim")
endif()
