if(TARGET pedipulation::sim)
  pedi_add_example(push_recovery SOURCES main.cpp LIBS pedipulation::sim)
endif()
