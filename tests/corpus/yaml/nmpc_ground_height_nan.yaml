limits:
  ground_height: .nan
