weights: 3
