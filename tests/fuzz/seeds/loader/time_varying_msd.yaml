# Lecture 2, §7: a time-varying model m(t) q'' + b(t) q' + k(t) q = u.
name: time_varying_msd
description: "Mass-spring-damper whose coefficients change with time (Lecture 2, §7)"
domain: translational
assumptions:
  - mass, damping and stiffness change explicitly with time (for example a draining tank)
  - the force law is still m(t) q'' = sum of forces, as in the lecture
parameters:
  m: {description: mass, unit: kg, time_varying: true}
  b: {description: damping coefficient, unit: N*s/m, time_varying: true}
  k: {description: stiffness, unit: N/m, time_varying: true}
inputs:
  u: {description: applied force, unit: N}
coordinates:
  q: {body: mass, inertia: m, description: displacement from equilibrium, positive: right}
elements:
  - {type: spring, k: k, between: [q, ground]}
  - {type: damper, b: b, between: [q, ground]}
  - {type: force, value: u, on: q, label: applied force u}
outputs:
  y: q
