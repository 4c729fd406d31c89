# Lecture 2, §6: idealized Coulomb friction F_C = -F0 sgn(q') in place of viscous damping.
name: coulomb_friction
description: "Mass-spring with idealized Coulomb friction (Lecture 2, §6)"
domain: translational
boundary:
  includes: [mass, spring, dry friction]
  excludes: [static friction at zero velocity, actuator dynamics]
assumptions:
  - rigid lumped mass in horizontal translation, linear spring
  - friction has constant magnitude F0 at nonzero velocity and opposes the motion
  - static friction at q' = 0 needs a more detailed model and is not included
parameters:
  m: {description: mass, unit: kg}
  k: {description: spring stiffness, unit: N/m}
  F0: {description: Coulomb friction force magnitude, unit: N}
inputs:
  u: {description: control force, unit: N}
disturbances:
  d: {description: disturbance force, unit: N}
coordinates:
  q: {body: mass, inertia: m, description: displacement from equilibrium, positive: right}
elements:
  - {type: spring, k: k, between: [q, ground]}
  - {type: coulomb_friction, F0: F0, between: [q, ground]}
  - {type: force, value: u, on: q, label: control force u}
  - {type: force, value: d, on: q, label: disturbance force d}
outputs:
  y: q
