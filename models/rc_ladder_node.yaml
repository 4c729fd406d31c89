# A three-section RC ladder by nodal analysis: the node voltages are the states, and KCL at
# each node gives C v_k' = (v_(k-1) - v_k)/R - (v_k - v_(k+1))/R (Dorf & Bishop, Palm).
name: rc_ladder_node
description: "Three-section RC ladder in node voltages (variables: node)"
domain: electrical
variables: node
objective: predict the voltage at the end of the ladder
boundary:
  includes: [voltage source, three resistors, three capacitors]
  excludes: [load on the last node, source impedance]
assumptions:
  - the elements are ideal and lumped; R and C are constant and equal in each section
  - nothing draws current from the last node
parameters:
  R: {description: section resistance, unit: ohm}
  C: {description: section capacitance, unit: F}
inputs:
  v_s: {description: source voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: v_s, between: [s, ground]}
  - {type: resistor, name: R1, R: R, between: [s, n1]}
  - {type: capacitor, name: C1, C: C, between: [n1, ground]}
  - {type: resistor, name: R2, R: R, between: [n1, n2]}
  - {type: capacitor, name: C2, C: C, between: [n2, ground]}
  - {type: resistor, name: R3, R: R, between: [n2, n3]}
  - {type: capacitor, name: C3, C: C, between: [n3, ground]}
outputs:
  y: {value: v_n3, description: voltage at the end of the ladder}
