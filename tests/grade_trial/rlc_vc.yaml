# A series RLC circuit with the capacitor voltage as the output, in the textbook's circuit
# variables: the inductor current and the capacitor voltage.
name: rlc_vc
description: "Series RLC circuit, capacitor voltage out (inductor current and capacitor voltage)"
domain: electrical
variables: element
objective: predict the capacitor voltage under the source voltage
boundary:
  includes: [voltage source, resistor, inductor, capacitor]
  excludes: [source impedance]
assumptions:
  - ideal lumped elements; R, L and C are constant
parameters:
  R: {description: resistance, unit: ohm}
  L: {description: inductance, unit: H}
  C: {description: capacitance, unit: F}
inputs:
  v_s: {description: source voltage, unit: V}
elements:
  - {type: voltage_source, name: Vs, value: v_s, between: [a, ground]}
  - {type: resistor, name: R1, R: R, between: [a, b]}
  - {type: inductor, name: L, L: L, between: [b, c]}
  - {type: capacitor, name: C, C: C, between: [c, ground]}
outputs:
  v_out: {value: v_C, description: capacitor voltage}
