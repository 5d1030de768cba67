pedi_add_example(nmpc_plan SOURCES main.cpp)
