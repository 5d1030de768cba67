horizon: [1, 2]
