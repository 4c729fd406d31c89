# Homework 3(c): classify m x'' + b(t) x' + k x = u.
name: hw3_c
description: "Homework 3(c): m x'' + b(t) x' + k x = u"
parameters:
  m: mass
  b: {description: damping coefficient that changes with time, time_varying: true}
  k: stiffness
inputs: {u: applied force}
coordinates: {x: {description: displacement}}
equations: ["m*x'' + b(t)*x' + k*x = u"]
outputs: {y: x}
