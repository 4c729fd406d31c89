ode: "m*q'' + b*q' + k*q = u + d"
output: "y = x2"
dynamics: "No."
