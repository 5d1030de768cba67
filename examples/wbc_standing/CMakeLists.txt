if(TARGET pedipulation::sim)
  pedi_add_example(wbc_standing SOURCES main.cpp LIBS pedipulation::sim)
endif()
