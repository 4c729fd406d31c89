# The Atwood machine: two masses on an inextensible rope over a pulley with inertia J. The rope
# makes y2 = -y1 (both measured upward) and turns the pulley by y1/r, so the moving inertia
# is m1 + m2 + J/r^2 and the net weight (m2 - m1) g drives it.
name: atwood
description: "Atwood machine: two masses on a rope over a pulley of inertia J, (m1 + m2 + J/r^2) y1'' = (m2 - m1) g"
domain: translational
objective: predict the acceleration of the masses of an Atwood machine
boundary:
  includes: [mass 1, mass 2, rope, pulley, gravity]
  excludes: [rope mass, rope stretch, axle friction, air drag]
assumptions:
  - the rope is inextensible and massless and does not slip on the pulley
  - the pulley turns on a frictionless axle; its moment of inertia is J, its radius r
  - both heights are measured upward, so the rope makes y2 = -y1
parameters:
  m1: {description: mass on the left, unit: kg}
  m2: {description: mass on the right, unit: kg}
  J: {description: pulley moment of inertia, unit: kg*m^2}
  r: {description: pulley radius, unit: m}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
coordinates:
  y1: {body: mass 1, inertia: m1, description: height of mass 1, positive: up}
  y2: {body: mass 2, inertia: m2, description: height of mass 2, positive: up}
elements:
  - {type: pulley, between: [y1, y2], radius: r, inertia: J}
  - {type: weight, on: y1, g: g}
  - {type: weight, on: y2, g: g}
outputs:
  y: {value: y1, description: height of mass 1}
