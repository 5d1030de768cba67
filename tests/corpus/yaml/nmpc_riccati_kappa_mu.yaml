riccati:
  kappa_mu: 2
