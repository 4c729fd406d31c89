# The dual of the series RLC: a parallel RLC fed by a current source, by the node method,
# C phi_a'' + phi_a'/R + phi_a/L = i in the node's flux linkage (phi_a' is its voltage).
name: rlc_parallel
description: "Parallel RLC circuit fed by a current source (node method)"
domain: electrical
method: node
objective: predict the voltage across the tank
boundary:
  includes: [current source, resistor, inductor, capacitor]
  excludes: [source output impedance]
assumptions:
  - the elements are ideal and lumped; R, L and C are constant
  - the source is an ideal current source i(t)
parameters:
  R: {description: resistance, unit: ohm}
  L: {description: inductance, unit: H}
  C: {description: capacitance, unit: F}
inputs:
  i: {description: source current, unit: A}
elements:
  - {type: current_source, name: I1, value: i, between: [ground, a]}
  - {type: resistor, name: R1, R: R, between: [a, ground]}
  - {type: inductor, name: L1, L: L, between: [a, ground]}
  - {type: capacitor, name: C1, C: C, between: [a, ground]}
outputs:
  y: {value: v_C1, description: voltage across the tank}
  i_out: {value: i_L1, description: inductor current}
