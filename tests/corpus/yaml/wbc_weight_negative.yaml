w_torque: -1
