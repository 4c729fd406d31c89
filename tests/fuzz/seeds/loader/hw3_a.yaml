# Homework 3(a): classify m x'' + b x' + k x = u.
name: hw3_a
description: "Homework 3(a): m x'' + b x' + k x = u"
parameters: {m: mass, b: damping coefficient, k: stiffness}
inputs: {u: applied force}
coordinates: {x: {description: displacement}}
equations: ["m*x'' + b*x' + k*x = u"]
outputs: {y: x}
