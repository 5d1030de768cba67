if(TARGET pedipulation::sim)
  pedi_add_example(stepping SOURCES main.cpp LIBS pedipulation::sim)
endif()
