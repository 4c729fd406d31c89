# Lecture 2, §6: a nonlinear (cubic) spring, Eqs. (9)-(10).
name: cubic_spring
description: "Mass with a cubic spring F_s = -k1 q - k3 q^3 (Lecture 2, Eq. 10)"
domain: translational
boundary:
  includes: [mass, nonlinear spring, damper]
  excludes: [actuator dynamics, sensor dynamics]
assumptions:
  - rigid lumped mass in horizontal translation
  - the spring force is -k1 q - k3 q^3 (a hardening spring when k3 > 0)
  - viscous damper, constant parameters
parameters:
  m: {description: mass, unit: kg}
  b: {description: viscous damping coefficient, unit: N*s/m}
  k1: {description: linear stiffness, unit: N/m}
  k3: {description: cubic stiffness, unit: N/m^3}
inputs:
  u: {description: control force, unit: N}
disturbances:
  d: {description: disturbance force, unit: N}
coordinates:
  q: {body: mass, inertia: m, description: displacement from equilibrium, positive: right}
elements:
  - {type: spring, law: "k1*delta + k3*delta^3", between: [q, ground], label: cubic spring}
  - {type: damper, b: b, between: [q, ground]}
  - {type: force, value: u, on: q, label: control force u}
  - {type: force, value: d, on: q, label: disturbance force d}
outputs:
  y: q
