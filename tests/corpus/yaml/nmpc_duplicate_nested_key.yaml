weights:
  grf: 1
  grf: 2
