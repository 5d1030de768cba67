riccati:
  pivot_tol: .nan
