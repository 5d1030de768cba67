# Closed-loop tests: the locomotion controller on the MuJoCo robot (pedipulation::sim), and
# off-screen rendering of the scene.
if(TARGET pedipulation::sim)
  pedi_add_gtest(test_closed_loop SOURCES test_closed_loop.cpp LIBS pedipulation::sim)
  # The TRBO-1D NMPC standing on a free board, its pose streamed as by motion capture.
  pedi_add_gtest(test_object_closed_loop SOURCES test_object_closed_loop.cpp LIBS pedipulation::sim)
  # Scooting in closed loop: two planned cycles, re-planning with a noisy board stream, a
  # board too heavy to plan for.
  pedi_add_gtest(test_scooting_closed_loop SOURCES test_scooting_closed_loop.cpp
                 LIBS pedipulation::sim)
  # The lateral-slide plan tracked by the TRBO-1D NMPC, one wheel on the 1 kg object.
  pedi_add_gtest(test_lateral_slide_closed_loop SOURCES test_lateral_slide_closed_loop.cpp
                 LIBS pedipulation::sim)
  # Off-screen rendering; skips (with the reason) where no EGL context can be made.
  pedi_add_gtest(test_offscreen_renderer SOURCES test_offscreen_renderer.cpp LIBS pedipulation::sim)
else()
  message(STATUS "tests/sim: pedipulation::sim not built (MuJoCo missing), skipping its tests")
endif()
