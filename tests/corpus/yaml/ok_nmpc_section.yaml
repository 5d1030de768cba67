nmpc:
  horizon: 20
