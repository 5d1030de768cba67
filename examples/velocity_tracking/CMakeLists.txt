if(TARGET pedipulation::sim)
  pedi_add_example(velocity_tracking SOURCES main.cpp LIBS pedipulation::sim)
endif()
