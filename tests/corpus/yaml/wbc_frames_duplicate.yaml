wheel_frames: [wheel_L_Link, wheel_L_Link]
