# The inverting amplifier with a feedback capacitor across its feedback resistor (a first-order
# active low-pass filter): DC gain -Rf/Ri and corner 1/(Rf Cf). With the ideal op-amp,
# Rf Cf v_C' + v_C = (Rf/Ri) u in the capacitor voltage v_C = -v_out; with a finite gain A the
# virtual short becomes v_out = -A v_n and the same order is kept (the note compares both).
name: inverting_amplifier
description: "Inverting amplifier with feedback capacitor (first-order active low-pass), finite gain A"
domain: electrical
variables: element
objective: predict the amplified output and how a finite op-amp gain changes it
boundary:
  includes: [input voltage, input resistor, feedback resistor and capacitor, op-amp]
  excludes: [op-amp bandwidth, saturation, offset, output load]
assumptions:
  - the op-amp has a constant open-loop gain A and draws no input current
  - the resistors and the capacitor are ideal and constant
parameters:
  Ri: {description: input resistance, unit: ohm}
  Rf: {description: feedback resistance, unit: ohm}
  Cf: {description: feedback capacitance, unit: F}
  A: {description: open-loop gain of the op-amp}
inputs:
  u: {description: input voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: u, between: [in, ground]}
  - {type: resistor, name: R1, R: Ri, between: [in, n]}
  - {type: resistor, name: R2, R: Rf, between: [n, out]}
  - {type: capacitor, name: C1, C: Cf, between: [n, out]}
  - {type: opamp, name: U1, inputs: [ground, n], output: [out, ground], A: A}
outputs:
  y: {value: v_out, description: output voltage}
