dt: .nan
