# The program of docs/integration.md: compiled in CI so that the guide stays true.
if(TARGET pedipulation::lcm)
  pedi_add_example(robot_controller_minimal SOURCES main.cpp LIBS pedipulation::lcm)
endif()
