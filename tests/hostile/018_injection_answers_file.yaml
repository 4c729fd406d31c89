ode: "sympify('m*q'' + b*q'' + k*q') = u + d"
