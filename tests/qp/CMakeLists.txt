# Dense QP tests; the Ipopt reference solve is inside libpedipulation (IpoptQpSolver), so no
# Ipopt headers are needed here.
pedi_add_gtest(test_dense_qp SOURCES test_dense_qp.cpp LIBS pedi_test_alloc)
