if(TARGET pedipulation::sim)
  pedi_add_example(filmstrip SOURCES main.cpp LIBS pedipulation::sim)
endif()
