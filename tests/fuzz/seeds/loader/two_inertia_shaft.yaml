# Two inertias on a flexible shaft: a motor rotor driving a load through a torsional spring.
name: two_inertia_shaft
description: "Motor and load inertias coupled by a flexible shaft (rotational, two bodies)"
domain: rotational
boundary:
  includes: [motor rotor, load, shaft stiffness and internal damping, bearing damping]
  excludes: [motor electrical dynamics, backlash, shaft mass]
assumptions:
  - both bodies are rigid inertias turning about one axis; the shaft is massless
  - the shaft is a linear torsional spring k with internal viscous damping c
  - each bearing has viscous damping (b1, b2)
parameters:
  J1: {description: motor inertia, unit: kg*m^2}
  J2: {description: load inertia, unit: kg*m^2}
  k: {description: shaft torsional stiffness, unit: N*m/rad}
  c: {description: shaft internal damping, unit: N*m*s/rad}
  b1: {description: motor bearing damping, unit: N*m*s/rad}
  b2: {description: load bearing damping, unit: N*m*s/rad}
inputs:
  tau: {description: motor torque, unit: N*m}
disturbances:
  tau_l: {description: "load torque, opposing positive rotation", unit: N*m}
coordinates:
  theta1: {body: motor, inertia: J1, description: motor angle, positive: counterclockwise}
  theta2: {body: load, inertia: J2, description: load angle, positive: counterclockwise}
elements:
  - {type: torsional_spring, k: k, between: [theta1, theta2], label: shaft stiffness}
  - {type: rotational_damper, b: c, between: [theta1, theta2], label: shaft damping}
  - {type: rotational_damper, b: b1, between: [theta1, ground], label: motor bearing}
  - {type: rotational_damper, b: b2, between: [theta2, ground], label: load bearing}
  - {type: torque, value: tau, on: theta1, label: motor torque}
  - {type: torque, value: tau_l, on: theta2, direction: negative, label: load torque}
outputs:
  y: {value: theta2, description: load angle}
