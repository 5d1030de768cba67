pedi_add_gtest(test_model_jacobians SOURCES test_generated_jacobians.cpp)
pedi_add_gtest(test_model_physics SOURCES test_trb_reference.cpp test_trb_physics.cpp
                                          test_model_wrappers.cpp)
pedi_add_gtest(test_model_hessians SOURCES test_generated_hessians.cpp)
