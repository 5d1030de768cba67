kp_torso_position: [1, 2]
