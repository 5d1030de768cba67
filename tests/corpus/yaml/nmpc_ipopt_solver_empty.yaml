ipopt:
  linear_solver: ''
