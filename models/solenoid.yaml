# A solenoid actuator (Woodson & Melcher; Palm §6.5): a coil whose inductance grows as the
# armature closes the gap, L(x) = L0/(1 + x/a), pulls the spring-loaded armature with the force
# (1/2) i^2 dL/dx (energy method) and sees the emf (dL/dx) x' i of its motion.
name: solenoid
description: "Solenoid actuator: coil with inductance L(x), armature on a spring (variables: element)"
domain: mixed
variables: element
objective: predict the armature position and the coil current under the applied voltage
boundary:
  includes: [voltage source, coil resistance, coil with position-dependent inductance, armature, return spring, damping]
  excludes: [magnetic saturation, eddy currents, end stops]
assumptions:
  - the magnetic circuit is linear in the current; L depends on the gap only
  - the armature moves along one axis; x is the gap, positive (right) opening it
parameters:
  R: {description: coil resistance, unit: ohm}
  L0: {description: coil inductance with the gap closed (x = 0), unit: H}
  a: {description: length over which the inductance halves, unit: m}
  m: {description: armature mass, unit: kg}
  k: {description: return spring stiffness, unit: N/m}
  b: {description: viscous damping, unit: N*s/m}
inputs:
  v: {description: coil voltage, unit: V}
coordinates:
  x: {inertia: m, description: armature position (gap opening), unit: m, positive: right}
elements:
  - {type: voltage_source, name: V1, value: v, between: [in, ground]}
  - {type: resistor, name: R1, R: R, between: [in, c]}
  - {type: solenoid, name: L1, L: "L0/(1 + x/a)", coordinate: x, between: [c, ground]}
  - {type: spring, k: k, between: [x, ground]}
  - {type: damper, b: b, between: [x, ground]}
outputs:
  y: {value: x, description: armature position}
  i: {value: i_L1, description: coil current}
  f: {value: f_L1, description: magnetic force on the armature}
