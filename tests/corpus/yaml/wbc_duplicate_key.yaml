w_torque: 0.001
w_torque: 0.002
