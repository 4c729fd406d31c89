# Two springs in series through a massless point: the junction's balance is algebraic, so the
# point is eliminated and the springs act as one, k1 k2/(k1 + k2).
name: springs_in_series
description: "A mass on two springs in series: the massless junction is eliminated (k = k1 k2/(k1 + k2))"
domain: translational
objective: predict the motion of the mass when the springs between it and the wall are in series
boundary:
  includes: [mass, spring k1, spring k2, junction between the springs]
  excludes: [mass of the springs and of the junction, friction]
assumptions:
  - the mass m slides horizontally without friction
  - the springs are linear; the junction between them has no mass
  - a massless point carries no net force, so the same force passes through both springs
parameters:
  m: {description: mass, unit: kg}
  k1: {description: stiffness of the spring at the mass, unit: N/m}
  k2: {description: stiffness of the spring at the wall, unit: N/m}
inputs:
  u: {description: applied force, unit: N}
coordinates:
  x1: {body: mass, inertia: m, description: displacement of the mass, positive: right}
  x2: {body: junction, description: displacement of the junction between the springs, positive: right}
elements:
  - {type: spring, k: k1, between: [x1, x2]}
  - {type: spring, k: k2, between: [x2, ground]}
  - {type: force, value: u, on: x1, label: applied force u}
outputs:
  y: {value: x1, description: position of the mass}
  s: {value: x2, description: position of the junction}
