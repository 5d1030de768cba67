if(TARGET pedipulation::sim)
  pedi_add_example(lateral_slide SOURCES main.cpp LIBS pedipulation::sim)
endif()
