horizon: 20
dt: 0.05
