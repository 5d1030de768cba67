nmpc:
  dt: 0.01
nmpc:
  dt: 0.02
