# Two carts joined by a massless rigid rod: the rod makes x2 = x1, so the two masses move as
# one body of mass m1 + m2 (a dependent store, like two capacitors in parallel).
name: rigid_pair
description: "Two carts joined by a massless rigid rod: one body of mass m1 + m2"
domain: translational
objective: predict the motion of two carts coupled by a rigid rod
boundary:
  includes: [cart 1, cart 2, rigid rod, spring, damper]
  excludes: [mass of the rod, rod compliance]
assumptions:
  - the rod is rigid and massless, so both carts have the same displacement
  - the spring holds cart 1 to the wall; the damper acts between cart 2 and the ground
  - the parameters are constant
parameters:
  m1: {description: mass of cart 1, unit: kg}
  m2: {description: mass of cart 2, unit: kg}
  k: {description: spring stiffness, unit: N/m}
  b: {description: damping coefficient, unit: N*s/m}
inputs:
  u: {description: force on cart 2, unit: N}
coordinates:
  x1: {body: cart 1, inertia: m1, description: displacement of cart 1, positive: right}
  x2: {body: cart 2, inertia: m2, description: displacement of cart 2, positive: right}
elements:
  - {type: spring, k: k, between: [x1, ground]}
  - {type: damper, b: b, between: [x2, ground]}
  - {type: rigid_link, between: [x1, x2]}
  - {type: force, value: u, on: x2, label: applied force u}
outputs:
  y: {value: x1, description: position of the pair}
