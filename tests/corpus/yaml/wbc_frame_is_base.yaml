wheel_frames: [base_Link, wheel_R_Link]
