# two_mesh in the capacitor voltages (variables: element): C1 v_C1' = (v - v_C1)/R1 -
# (v_C1 - v_C2)/R2 and R2 C2 v_C2' = v_C1 - v_C2. An answer may still be written in mesh
# charges, R1 q1' + (q1 - q2)/C1 = v and R2 q2' + q2/C2 + (q2 - q1)/C1 = 0: check derives the
# loop equations once more and grades it there (the meshes in any order and direction).
name: two_mesh_element_states
description: "Two-mesh RC circuit in its capacitor voltages (variables: element)"
variables: element
domain: electrical
objective: predict the voltage on the second capacitor
boundary:
  includes: [voltage source, two resistors, two capacitors]
  excludes: [load on the output]
assumptions:
  - the elements are ideal and lumped; R1, R2, C1 and C2 are constant
parameters:
  R1: {description: first resistance, unit: ohm}
  R2: {description: second resistance, unit: ohm}
  C1: {description: shared capacitance, unit: F}
  C2: {description: output capacitance, unit: F}
inputs:
  v: {description: applied voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: v, between: [a, ground]}
  - {type: resistor, name: R1, R: R1, between: [a, b]}
  - {type: capacitor, name: C1, C: C1, between: [b, ground]}
  - {type: resistor, name: R2, R: R2, between: [b, c]}
  - {type: capacitor, name: C2, C: C2, between: [c, ground]}
outputs:
  y: {value: v_C2, description: output voltage}
