horizon: 20
horizon: 30
