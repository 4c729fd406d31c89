ode: "m*q'' + b*q' + k*q = u + d"
output: "y = x2"
dynamics: "No; the measured output does not change the plant."
