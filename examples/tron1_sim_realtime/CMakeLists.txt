if(TARGET pedipulation::sim AND TARGET pedipulation::lcm)
  pedi_add_example(tron1_sim_realtime SOURCES main.cpp LIBS pedipulation::sim pedipulation::lcm)
endif()
