# The unity-gain Sallen-Key low-pass filter (a voltage follower with two RC sections): in the
# capacitor voltages, v_out/u = 1/(R1 R2 C1 C2 s^2 + C2 (R1 + R2) s + 1), the second-order
# filter of many control loops' anti-aliasing stage.
name: sallen_key_lowpass
description: "Unity-gain Sallen-Key low-pass filter with an ideal op-amp (variables: element)"
domain: electrical
variables: element
objective: predict the filtered output voltage
boundary:
  includes: [input voltage, two resistors, two capacitors, op-amp follower]
  excludes: [op-amp bandwidth and saturation, source impedance, output load]
assumptions:
  - the op-amp is ideal and wired as a voltage follower
  - the resistors and capacitors are ideal and constant
parameters:
  R1: {description: first resistance, unit: ohm}
  R2: {description: second resistance, unit: ohm}
  C1: {description: feedback capacitance, unit: F}
  C2: {description: grounded capacitance, unit: F}
inputs:
  u: {description: input voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: u, between: [in, ground]}
  - {type: resistor, name: Ra, R: R1, between: [in, a]}
  - {type: resistor, name: Rb, R: R2, between: [a, b]}
  - {type: capacitor, name: Ca, C: C1, between: [a, out]}
  - {type: capacitor, name: Cb, C: C2, between: [b, ground]}
  - {type: opamp, name: U1, inputs: [b, out], output: [out, ground]}
outputs:
  y: {value: v_out, description: output voltage}
