# Two meshes sharing the capacitor C1: Kirchhoff's loop law in the mesh charges q1, q2 is of
# order 3, but q1 and q2 enter only as q_C1 = q1 - q2 and through i2 = q2', so the model is
# of order 2. Answers in the mesh charges are right (check notes the minimal order).
name: two_mesh_rlc
description: "Two meshes sharing a capacitor: R1 in mesh 1, an inductor and R2 in mesh 2"
domain: electrical
objective: predict the current in the inductor
assumptions:
  - the elements are ideal and lumped; R1, R2, C and L are constant
parameters:
  R1: {description: first resistance, unit: ohm}
  R2: {description: second resistance, unit: ohm}
  C: {description: shared capacitance, unit: F}
  L: {description: inductance, unit: H}
inputs:
  V: {description: applied voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: V, between: [a, ground]}
  - {type: resistor, name: R1, R: R1, between: [a, b]}
  - {type: capacitor, name: C1, C: C, between: [b, ground]}
  - {type: inductor, name: L1, L: L, between: [b, c]}
  - {type: resistor, name: R2, R: R2, between: [c, ground]}
outputs:
  y: {value: i_L1, description: inductor current}
