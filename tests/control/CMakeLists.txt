# The locomotion controller's parts without a simulator: the state mapping, the plan hand-over,
# the triple buffer, allocation-free and exception-free ticks, the stand-up sequence.
pedi_add_gtest(test_control SOURCES test_state_mapping.cpp test_plan_handover.cpp
                                    test_locomotion_controller.cpp test_stand_up.cpp
               LIBS pedi_test_alloc Threads::Threads)
