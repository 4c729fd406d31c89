ode: &e "m*q'' + b*q' + k*q = u + d"
state: *e
