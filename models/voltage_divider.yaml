# The voltage divider, in the lecture's loop charges (the default variables): one loop, no
# store, so the model is static (order 0): v_out = R2/(R1 + R2) v_in, and the loop current
# v_in/(R1 + R2).
name: voltage_divider
description: "Voltage divider: static v_out = R2/(R1 + R2) v_in"
domain: electrical
objective: predict the divided voltage and the current the divider draws
boundary:
  includes: [input voltage, two resistors]
  excludes: [source impedance, output load]
assumptions:
  - the resistors are ideal and constant
parameters:
  R1: {description: upper resistance, unit: ohm}
  R2: {description: lower resistance, unit: ohm}
inputs:
  v_in: {description: input voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: v_in, between: [in, ground]}
  - {type: resistor, name: Ra, R: R1, between: [in, out]}
  - {type: resistor, name: Rb, R: R2, between: [out, ground]}
outputs:
  y: {value: v_out, description: output voltage}
  i: {value: i_Ra, description: current through the divider}
