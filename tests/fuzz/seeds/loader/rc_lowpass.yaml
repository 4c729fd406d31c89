# The RC low-pass filter: R q' + q/C = v_in in the loop charge, C v_out' + v_out/R = v_in/R at
# the output node (method: node).
name: rc_lowpass
description: "RC low-pass filter: first order, time constant R C"
domain: electrical
objective: predict the filtered output voltage
boundary:
  includes: [voltage source, resistor, capacitor]
  excludes: [load on the output, source impedance]
assumptions:
  - the elements are ideal and lumped; R and C are constant
  - nothing draws current from the output node
parameters:
  R: {description: resistance, unit: ohm}
  C: {description: capacitance, unit: F}
inputs:
  v_in: {description: input voltage, unit: V}
coordinates:
  q: {body: C1, description: charge of the capacitor}
elements:
  - {type: voltage_source, name: V1, value: v_in, between: [in, ground]}
  - {type: resistor, name: R1, R: R, between: [in, out]}
  - {type: capacitor, name: C1, C: C, between: [out, ground]}
outputs:
  v_out: {value: v_C1, description: output voltage}
