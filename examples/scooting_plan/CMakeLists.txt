pedi_add_example(scooting_plan SOURCES main.cpp)
