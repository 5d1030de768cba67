limits:
  nope: 1
