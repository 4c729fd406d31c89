name: circuit
domain: electrical
parameters:
  R: {description: resistance}
  C: {description: capacitance}
inputs:
  v: {description: voltage}
  w: {description: second voltage}
elements:
  - {type: current_source, name: I1, value: v, between: [a, ground]}
  - {type: current_source, name: I2, value: w, between: [a, b]}
  - {type: capacitor, name: C1, C: C, between: [b, ground]}
