horizon: 2.5
