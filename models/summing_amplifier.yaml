# The inverting summing amplifier: two inputs through R1 and R2 into the virtual ground, Rf in
# feedback. Static (order 0): v_out = -(Rf/R1) v1 - (Rf/R2) v2, so D = [-Rf/R1, -Rf/R2].
name: summing_amplifier
description: "Inverting summing amplifier with an ideal op-amp: v_out = -(Rf/R1) v1 - (Rf/R2) v2"
domain: electrical
variables: element
objective: predict the weighted sum of two input voltages
boundary:
  includes: [two input voltages, two input resistors, feedback resistor, ideal op-amp]
  excludes: [op-amp bandwidth and saturation, offset, source impedances, output load]
assumptions:
  - the op-amp is ideal (infinite gain, no input current) and does not saturate
  - the resistors are ideal and constant
parameters:
  R1: {description: first input resistance, unit: ohm}
  R2: {description: second input resistance, unit: ohm}
  Rf: {description: feedback resistance, unit: ohm}
inputs:
  v1: {description: first input voltage, unit: V}
  v2: {description: second input voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: v1, between: [a, ground]}
  - {type: voltage_source, name: V2, value: v2, between: [b, ground]}
  - {type: resistor, name: Ra, R: R1, between: [a, n]}
  - {type: resistor, name: Rb, R: R2, between: [b, n]}
  - {type: resistor, name: Rc, R: Rf, between: [n, out]}
  - {type: opamp, name: U1, inputs: [ground, n], output: [out, ground]}
outputs:
  y: {value: v_out, description: output voltage}
