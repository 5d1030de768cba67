if(TARGET pedipulation::sim)
  pedi_add_example(stand_up SOURCES main.cpp LIBS pedipulation::sim)
endif()
