# The armature-controlled DC motor: the armature loop and the rotor, coupled by the back emf
# Ke w and the torque Kt i:  L i' + R i + Ke w = V,  J w' + b w = Kt i - tl.
name: dc_motor
description: "Armature-controlled DC motor driving an inertia with viscous friction"
domain: mixed
objective: predict the rotor speed under the armature voltage and a load torque
boundary:
  includes: [armature circuit, rotor inertia, bearing friction]
  excludes: [amplifier dynamics, brush drop, magnetic saturation, shaft flexibility]
assumptions:
  - the armature has constant resistance R and inductance L
  - the field is constant, so the back emf is Ke w and the torque Kt i
  - the rotor and load are one rigid inertia J with viscous friction b
parameters:
  R: {description: armature resistance, unit: ohm}
  L: {description: armature inductance, unit: H}
  Ke: {description: back-emf constant, unit: V*s/rad}
  Kt: {description: torque constant, unit: N*m/A}
  J: {description: rotor and load inertia, unit: kg*m^2}
  b: {description: viscous friction coefficient, unit: N*m*s/rad}
inputs:
  V: {description: armature voltage, unit: V}
disturbances:
  tl: {description: load torque, unit: N*m}
coordinates:
  q: {domain: electrical, velocity: i, description: charge through the armature, positive: current into the + terminal}
  theta: {domain: rotational, body: rotor, inertia: J, velocity: w, description: rotor angle, positive: counterclockwise}
elements:
  - {type: voltage_source, name: Va, value: V, between: [a, ground]}
  - {type: resistor, name: Ra, R: R, between: [a, b]}
  - {type: inductor, name: La, L: L, between: [b, c]}
  - {type: dc_motor, name: M, between: [c, ground], shaft: theta, Ke: Ke, Kt: Kt}
  - {type: rotational_damper, b: b, between: [theta, ground]}
  - {type: torque, value: tl, on: theta, direction: negative, label: load torque tl}
outputs:
  y: {value: w, description: rotor speed}
  i_a: {value: i_La, description: armature current}
