# The spring pendulum (elastic pendulum): a bob on a spring of free length L0 hinged at a fixed
# pivot, by Lagrange's equations. s is the spring's stretch, theta its angle from the
# downward vertical; the bob is at distance L0 + s from the pivot.
name: spring_pendulum
description: "Spring pendulum: a bob on a linear spring, swinging and stretching (Lagrange's equations)"
domain: mixed
boundary:
  includes: [bob, spring, gravity]
  excludes: [spring mass, bending of the spring, damping]
assumptions:
  - the bob is a point mass m; the spring is massless, linear with stiffness k, free length L0
  - the spring stays straight along the line from the pivot to the bob
parameters:
  m: {description: bob mass, unit: kg}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
  k: {description: spring stiffness, unit: N/m}
  L0: {description: free length of the spring, unit: m}
disturbances:
  d: {description: torque on the swing about the pivot, unit: N*m}
coordinates:
  s: {description: stretch of the spring beyond L0, positive: longer, domain: translational}
  theta: {description: spring angle from the downward vertical, positive: counterclockwise, domain: rotational}
bodies:
  bob: {mass: m, position: ["(L0 + s)*sin(theta)", "-(L0 + s)*cos(theta)"]}
gravity: g
elements:
  - {type: spring, k: k, between: [s, ground], label: spring k}
  - {type: torque, value: d, on: theta, label: disturbance torque d}
outputs:
  y: s
