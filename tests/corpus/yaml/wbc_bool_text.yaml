qp_warm_start: maybe
