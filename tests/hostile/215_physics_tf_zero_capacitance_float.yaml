# Lecture 2, §9 and Table 3: the series RLC circuit, L q_e'' + R q_e' + q_e/C = v.
name: rlc_series
description: "Series RLC circuit driven by a voltage source (Lecture 2, §9, Table 3)"
domain: electrical
objective: predict the capacitor charge (and voltage) under the applied voltage
boundary:
  includes: [voltage source, resistor, inductor, capacitor]
  excludes: [wire resistance, source internal impedance]
assumptions:
  - the elements are ideal and lumped; R, L and C are constant
  - the source is an ideal voltage source v(t)
parameters:
  R: {description: resistance, unit: ohm}
  L: {description: inductance, unit: H}
  C: {description: capacitance, unit: F}
inputs:
  v: {description: applied voltage, unit: V}
coordinates:
  q_e: {body: C1, description: charge of the capacitor, positive: clockwise loop current}
elements:
  - {type: voltage_source, name: V1, value: v, between: [a, ground]}
  - {type: resistor, name: R1, R: R, between: [a, b]}
  - {type: inductor, name: L1, L: L, between: [b, c]}
  - {type: capacitor, name: C1, C: C, between: [c, ground]}
outputs:
  y: {value: v_C1, description: capacitor voltage}
