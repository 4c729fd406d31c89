# Two capacitors in parallel form a loop of capacitors: KVL ties their voltages, so the circuit
# has one state, not two. modelgen finds the loop and lowers the order:
# R q_C1' + ... reduces to R q' + q/(C1 + C2) = v.
name: capacitor_loop
description: "RC circuit with two capacitors in parallel: a capacitor loop lowers the order"
domain: electrical
objective: predict the voltage across the capacitor pair
boundary:
  includes: [voltage source, resistor, two capacitors]
  excludes: [wiring inductance between the capacitors]
assumptions:
  - the elements are ideal and lumped; R, C1 and C2 are constant
  - the wires between the capacitors have no resistance or inductance (so their voltages are equal at every instant)
parameters:
  R: {description: resistance, unit: ohm}
  C1: {description: first capacitance, unit: F}
  C2: {description: second capacitance, unit: F}
inputs:
  v: {description: applied voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: v, between: [a, ground]}
  - {type: resistor, name: R1, R: R, between: [a, b]}
  - {type: capacitor, name: C1, C: C1, between: [b, ground]}
  - {type: capacitor, name: C2, C: C2, between: [b, ground]}
outputs:
  y: {value: v_C1, description: voltage across the capacitors}
  i_2: {value: i_C2, description: current into the second capacitor}
