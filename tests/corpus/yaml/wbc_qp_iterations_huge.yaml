qp_max_iterations: 1e12
