horizn: 20
