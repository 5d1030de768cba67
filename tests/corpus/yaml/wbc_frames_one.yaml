wheel_frames: [wheel_L_Link]
