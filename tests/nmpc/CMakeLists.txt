# NMPC tests: same optimum as Ipopt, constraints and physics on the four reference instances
# (nmpc_instances.hpp), DARE terminal weight, statuses/fallbacks, warm start, RTI, no allocation.
pedi_add_gtest(test_nmpc_vs_ipopt SOURCES test_nmpc_vs_ipopt.cpp)
pedi_add_gtest(test_nmpc_robustness SOURCES test_nmpc_robustness.cpp LIBS pedi_test_alloc)
pedi_add_gtest(test_nmpc_hessian SOURCES test_nmpc_hessian.cpp)
pedi_add_gtest(test_nmpc_threads SOURCES test_nmpc_threads.cpp)
pedi_add_gtest(test_nmpc_chord SOURCES test_nmpc_chord.cpp)
pedi_add_gtest(test_nmpc_config SOURCES test_nmpc_config.cpp)
# the Riccati IPM's iterates, bitwise, against recorded values
pedi_add_gtest(test_riccati_bitwise SOURCES test_riccati_bitwise.cpp)
pedi_add_gtest(test_nmpc_trajectory SOURCES test_nmpc_trajectory.cpp)
# what solve() and feedback() hand out: finite and within the limits, or flagged
pedi_add_gtest(test_nmpc_commands SOURCES test_nmpc_commands.cpp)
