# The spring pendulum in polar coordinates: the bob at distance r from a fixed pivot, on a
# spring of free length L0, by Lagrange's equations. The spring's length is |r|; r is declared
# range: positive (a distance is never negative), so the spring pulls with k (r - L0), the
# textbook's form, instead of k r - k L0 sgn(r). (spring_pendulum writes the same system in
# the stretch s = r - L0.)
name: radial_spring_pendulum
description: "Spring pendulum in polar coordinates (r, theta): a bob on a linear spring from a fixed pivot"
domain: mixed
boundary:
  includes: [bob, spring, gravity, air drag on the swing]
  excludes: [spring mass, bending of the spring]
assumptions:
  - the bob is a point mass m; the spring is massless, linear with stiffness k, free length L0
  - the spring stays straight along the line from the pivot to the bob, and never passes through the pivot (r > 0)
parameters:
  m: {description: bob mass, unit: kg}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
  k: {description: spring stiffness, unit: N/m}
  L0: {description: free length of the spring, unit: m}
  b: {description: damping of the spring's stretching, unit: N*s/m}
disturbances:
  d: {description: torque on the swing about the pivot, unit: N*m}
coordinates:
  r: {description: distance of the bob from the pivot, positive: outward, range: positive, domain: translational}
  theta: {description: spring angle from the downward vertical, positive: counterclockwise, domain: rotational}
bodies:
  bob: {mass: m, position: ["r*sin(theta)", "-r*cos(theta)"]}
gravity: g
elements:
  - {type: point_spring, k: k, length: L0, between: [bob, ground], label: spring k}
  - {type: point_damper, b: b, between: [bob, ground], label: damper b}
  - {type: torque, value: d, on: theta, label: disturbance torque d}
outputs:
  y1: r
  y2: theta
