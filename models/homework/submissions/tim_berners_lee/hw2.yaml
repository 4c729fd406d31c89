# An answer homework 2 does not ask for (the order) is checked but earns nothing.
ode: "m*q'' + b*q' + k*q = u + d"
output: "y = x2"
order: 2
dynamics: "No."
