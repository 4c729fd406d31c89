name: rc
domain: electrical
parameters:
  R: {description: resistance}
  C: {description: capacitance}
inputs:
  v: {description: voltage}
elements:
  - {type: voltage_source, name: V1, value: v, between: [a, ground]}
  - {type: resistor, name: 'R\input{x}', R: R, between: [a, b]}
  - {type: capacitor, name: C1, C: C, between: [b, ground]}
