# Lecture 2, §5: the mass-spring-damper of Fig. 2, Eq. (8).
name: mass_spring_damper
description: "Mass-spring-damper with control and disturbance forces (Lecture 2, Eq. 8)"
domain: translational
objective: predict the horizontal motion of the mass under the control force
boundary:
  includes: [mass, spring, damper]
  excludes: [actuator dynamics, sensor dynamics]
assumptions:
  - the moving body is rigid and is a lumped mass m; horizontal translation is its only motion
  - the spring is linear with stiffness k
  - the damper is viscous with coefficient b
  - m, k and b are constant
  - Coulomb friction, backlash, structural flexibility and geometric nonlinearities are neglected
  - actuator and sensor dynamics are not included in the plant model
parameters:
  m: {description: mass, unit: kg, value: .inf}
  b: {description: viscous damping coefficient, unit: N*s/m}
  k: {description: spring stiffness, unit: N/m}
inputs:
  u: {description: applied control force, unit: N}
disturbances:
  d: {description: external disturbance force, unit: N}
coordinates:
  q: {body: mass, inertia: m, description: displacement of the mass from equilibrium, positive: right}
elements:
  - {type: spring, k: k, between: [q, ground]}
  - {type: damper, b: b, between: [q, ground]}
  - {type: force, value: u, on: q, label: control force u}
  - {type: force, value: d, on: q, label: disturbance force d}
outputs:
  y: {value: q, description: position of the mass}
