# Two meshes sharing a capacitor (a two-stage RC ladder). Mesh charges q1, q2; the shared C1
# carries q1 - q2, so KVL gives R1 q1' + (q1 - q2)/C1 = v and R2 q2' + q2/C2 + (q2 - q1)/C1 = 0.
name: two_mesh
description: "Two-mesh RC circuit whose meshes share the capacitor C1"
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
coordinates:
  q1: {body: R1, description: "charge of mesh 1 (source, R1, shared C1)", positive: clockwise}
  q2: {body: R2, description: "charge of mesh 2 (shared C1, R2, C2)", positive: clockwise}
elements:
  - {type: voltage_source, name: V1, value: v, between: [a, ground]}
  - {type: resistor, name: R1, R: R1, between: [a, b]}
  - {type: capacitor, name: C1, C: C1, between: [b, ground]}
  - {type: resistor, name: R2, R: R2, between: [b, c]}
  - {type: capacitor, name: C2, C: C2, between: [c, ground]}
outputs:
  y: {value: v_C2, description: output voltage}
