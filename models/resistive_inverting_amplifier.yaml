# The inverting amplifier with resistors only (Nise, Ogata, Dorf): R1 from the input to the
# inverting node, R2 in feedback, the + input grounded. Nothing stores energy, so the model is
# static (order 0): the ideal op-amp's virtual short gives v_out = -(R2/R1) v_in, D = [-R2/R1].
name: resistive_inverting_amplifier
description: "Inverting amplifier (R1 in, R2 feedback, ideal op-amp): static gain -R2/R1"
domain: electrical
variables: node
objective: predict the output voltage of an inverting gain stage
boundary:
  includes: [input voltage, input resistor, feedback resistor, ideal op-amp]
  excludes: [op-amp bandwidth and saturation, offset, source impedance, output load]
assumptions:
  - the op-amp is ideal (infinite gain, no input current) and does not saturate
  - the resistors are ideal and constant
parameters:
  R1: {description: input resistance, unit: ohm}
  R2: {description: feedback resistance, unit: ohm}
inputs:
  v_in: {description: input voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: v_in, between: [in, ground]}
  - {type: resistor, name: Ra, R: R1, between: [in, n]}
  - {type: resistor, name: Rb, R: R2, between: [n, out]}
  - {type: opamp, name: U1, inputs: [ground, n], output: [out, ground]}
outputs:
  y: {value: v_out, description: output voltage}
  i_in: {value: i_Ra, description: input current drawn from the source}
