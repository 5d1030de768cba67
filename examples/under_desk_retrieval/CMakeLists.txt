if(TARGET pedipulation::sim)
  pedi_add_example(under_desk_retrieval SOURCES main.cpp LIBS pedipulation::sim)
endif()
