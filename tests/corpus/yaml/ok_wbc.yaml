wbc:
  w_torque: 0.001
