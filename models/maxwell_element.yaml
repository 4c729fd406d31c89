# The Maxwell element: a spring in series with a damper. The massless junction's balance is
# first order, b x2' + k (x2 - x1) = 0, so the junction adds one state, not two.
name: maxwell_element
description: "A mass on a spring in series with a damper (the Maxwell element): the massless junction is first order"
domain: translational
objective: predict the motion of a mass held by a viscoelastic (Maxwell) support
boundary:
  includes: [mass, spring, damper, junction between spring and damper]
  excludes: [mass of the junction, friction]
assumptions:
  - the mass m slides horizontally without friction
  - the spring and the damper are linear; the point between them has no mass
  - the damper's other end is fixed to the wall
parameters:
  m: {description: mass, unit: kg}
  k: {description: spring stiffness, unit: N/m}
  b: {description: damping coefficient, unit: N*s/m}
inputs:
  u: {description: applied force, unit: N}
coordinates:
  x1: {body: mass, inertia: m, description: displacement of the mass, positive: right}
  x2: {body: junction, description: displacement of the spring-damper junction, positive: right}
elements:
  - {type: spring, k: k, between: [x1, x2]}
  - {type: damper, b: b, between: [x2, ground]}
  - {type: force, value: u, on: x1, label: applied force u}
outputs:
  y: {value: x1, description: position of the mass}
