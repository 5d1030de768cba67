pedi_add_example(trb_rollout SOURCES main.cpp)
