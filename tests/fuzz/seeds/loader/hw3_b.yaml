# Homework 3(b): classify m x'' + b x' + k x^3 = u.
name: hw3_b
description: "Homework 3(b): m x'' + b x' + k x^3 = u"
parameters: {m: mass, b: damping coefficient, k: cubic stiffness}
inputs: {u: applied force}
coordinates: {x: {description: displacement}}
equations: ["m*x'' + b*x' + k*x^3 = u"]
outputs: {y: x}
