if(TARGET pedipulation::sim)
  pedi_add_example(scooting SOURCES main.cpp LIBS pedipulation::sim)
endif()
