# State estimator: unit tests on the rbd model alone, and MuJoCo tests (driving, noise, slip,
# the closed loop on the estimate) when pedipulation::sim is built.
pedi_add_gtest(test_estimation SOURCES test_state_estimator.cpp test_object_tracker.cpp
                                       test_object_observer.cpp
               LIBS pedi_test_alloc)
if(TARGET pedipulation::sim)
  pedi_add_gtest(test_estimation_sim SOURCES test_estimator_sim.cpp LIBS pedipulation::sim)
  pedi_add_gtest(test_object_observer_sim SOURCES test_object_observer_sim.cpp
                 LIBS pedipulation::sim)
else()
  message(STATUS "tests/estimation: pedipulation::sim not built (MuJoCo missing), skipping test_estimation_sim")
endif()
