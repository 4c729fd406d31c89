# A mass hanging from a spring and damper, with gravity: a linear model with constant forcing.
name: hanging_mass
description: "Vertical mass-spring-damper with gravity; z measured from the unstretched spring"
domain: translational
boundary:
  includes: [mass, spring, damper, gravity]
  excludes: [air drag, actuator dynamics]
assumptions:
  - the mass moves vertically; z = 0 where the spring is unstretched, positive up
  - linear spring and viscous damper; constant parameters
parameters:
  m: {description: mass, unit: kg}
  b: {description: viscous damping coefficient, unit: N*s/m}
  k: {description: spring stiffness, unit: N/m}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
inputs:
  u: {description: applied upward force, unit: N}
coordinates:
  z: {body: mass, inertia: m, description: height above the unstretched position, positive: up}
elements:
  - {type: spring, k: k, between: [z, ground]}
  - {type: damper, b: b, between: [z, ground]}
  - {type: weight, on: z, g: g}
  - {type: force, value: u, on: z, label: applied force u}
outputs:
  y: z
