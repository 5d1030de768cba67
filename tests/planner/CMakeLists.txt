pedi_add_gtest(test_planner SOURCES test_scooting_transcription.cpp test_scooting_planner.cpp)
pedi_add_gtest(test_planner_timing SOURCES test_cycle_timing.cpp)
# Plans lifted to the TRBO-1D NMPC reference, checked on the 3D model.
pedi_add_gtest(test_plan_lifting SOURCES test_plan_lifting.cpp)
pedi_add_gtest(test_lateral_planner SOURCES test_lateral_slide_transcription.cpp
               test_lateral_slide_planner.cpp)
