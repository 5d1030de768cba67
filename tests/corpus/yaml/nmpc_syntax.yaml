horizon: [20
