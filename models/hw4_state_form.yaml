# Homework 4 and Lecture 2 §8, Eqs. (12)-(14): m q'' + b q' + k q = u in the states x1 = q, x2 = q'.
name: hw4_state_form
description: "Homework 4: m q'' + b q' + k q = u as two first-order equations (Eqs. 12-14)"
domain: translational
assumptions:
  - the mass-spring-damper of Eq. (8) with d(t) = 0
parameters:
  m: {description: mass, unit: kg}
  b: {description: viscous damping coefficient, unit: N*s/m}
  k: {description: spring stiffness, unit: N/m}
inputs:
  u: {description: applied control force, unit: N}
coordinates:
  q: {body: mass, inertia: m, description: displacement from equilibrium, positive: right}
elements:
  - {type: spring, k: k, between: [q, ground]}
  - {type: damper, b: b, between: [q, ground]}
  - {type: force, value: u, on: q, label: control force u}
states: [x1, x2]
outputs:
  y: {value: q, description: position of the mass}
