# Tron1 hardware adapter (pedi::hw::tron1): mirror layouts, the joint map, conversions and the
# safety layer without the SDK; the MuJoCo robot played through the SDK-shaped structs when
# pedipulation::sim is built.
pedi_add_gtest(test_hw_tron1 SOURCES test_sdk_types.cpp test_joint_map.cpp test_conversions.cpp
                                     test_safety_guard.cpp LIBS pedi_test_alloc)
if(TARGET pedipulation::sim)
  pedi_add_gtest(test_hw_tron1_sim SOURCES test_adapter_loop.cpp LIBS pedipulation::sim)
else()
  message(STATUS "tests/hw: pedipulation::sim not built (MuJoCo missing), skipping test_hw_tron1_sim")
endif()
