horizon: 100000
