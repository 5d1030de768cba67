tol: .inf
