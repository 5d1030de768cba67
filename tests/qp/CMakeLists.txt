pedi_add_gtest(test_dense_qp SOURCES test_dense_qp.cpp LIBS pedi_test_alloc)
