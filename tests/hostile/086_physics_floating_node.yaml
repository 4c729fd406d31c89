name: circuit
domain: electrical
parameters:
  R: {description: resistance}
  C: {description: capacitance}
inputs:
  v: {description: voltage}
  w: {description: second voltage}
elements:
  - {type: voltage_source, name: V1, value: v, between: [a, ground]}
  - {type: resistor, name: R1, R: R, between: [a, ground]}
  - {type: capacitor, name: C1, C: C, between: [x, y]}
