# The non-inverting amplifier: the input on the + terminal, R1 from the inverting node to
# ground and R2 in feedback. Static (order 0): v_out = (1 + R2/R1) v_in.
name: noninverting_amplifier
description: "Non-inverting amplifier with an ideal op-amp: static gain 1 + R2/R1"
domain: electrical
variables: element
objective: predict the output voltage of a non-inverting gain stage
boundary:
  includes: [input voltage, grounded resistor, feedback resistor, ideal op-amp]
  excludes: [op-amp bandwidth and saturation, offset, source impedance, output load]
assumptions:
  - the op-amp is ideal (infinite gain, no input current) and does not saturate
  - the resistors are ideal and constant
parameters:
  R1: {description: resistance from the inverting input to ground, unit: ohm}
  R2: {description: feedback resistance, unit: ohm}
inputs:
  v_in: {description: input voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: v_in, between: [in, ground]}
  - {type: resistor, name: Ra, R: R1, between: [n, ground]}
  - {type: resistor, name: Rb, R: R2, between: [n, out]}
  - {type: opamp, name: U1, inputs: [in, n], output: [out, ground]}
outputs:
  y: {value: v_out, description: output voltage}
