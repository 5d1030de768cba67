# The real-time runner: its clocks, histograms, schedule and signals (always); the whole
# controller in wall-clock time against the MuJoCo robot through the in-process link when
# pedipulation::sim is built.
pedi_add_gtest(test_runtime SOURCES test_runtime_parts.cpp LIBS pedi_test_alloc Threads::Threads)
if(TARGET pedipulation::sim)
  # Wall-clock runs that pin real-time threads to CPUs 0 and 1 where permitted: one at a time
  # (two of them under ctest -j starve each other's simulator).
  pedi_add_gtest(test_realtime_sim SOURCES test_realtime_sim.cpp
                 LIBS pedipulation::sim pedi_test_alloc PROPERTIES RESOURCE_LOCK pedi_realtime_cpus)
else()
  message(STATUS "tests/runtime: pedipulation::sim not built (MuJoCo missing), skipping test_realtime_sim")
endif()

# The two-process example (sim and controller over LCM tcpq on 127.0.0.1, a free port): the
# robot is controlled for 3 s without a damping tick and the simulator's last command is the
# damping one (its exit status).
if(PEDI_BUILD_EXAMPLES AND TARGET pedipulation::sim AND TARGET pedipulation::lcm)
  add_test(NAME example_tron1_sim_realtime
           COMMAND $<TARGET_FILE:tron1_sim_realtime> --duration 3 --port 0
                   --out ${CMAKE_CURRENT_BINARY_DIR}/tron1_sim_realtime)
  set_tests_properties(example_tron1_sim_realtime PROPERTIES TIMEOUT 120
                                                              RESOURCE_LOCK pedi_realtime_cpus)
endif()
