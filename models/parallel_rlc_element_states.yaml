# The parallel RLC circuit in the textbook's state variables (Nise §3.5, Ogata §3-3): the
# capacitor voltage and the inductor current, C v' + v/R + i_L = i_s and L i_L' = v, written by
# KCL over the capacitor's cutset and KVL around the inductor's loop (a normal tree).
name: parallel_rlc_element_states
description: "Parallel RLC circuit in capacitor voltage and inductor current (variables: element)"
domain: electrical
variables: element
objective: predict the tank voltage and the inductor current under the source current
boundary:
  includes: [current source, resistor, inductor, capacitor]
  excludes: [source output impedance, wire resistance]
assumptions:
  - the elements are ideal and lumped; R, L and C are constant
  - the source is an ideal current source i_s(t)
parameters:
  R: {description: resistance, unit: ohm}
  L: {description: inductance, unit: H}
  C: {description: capacitance, unit: F}
inputs:
  i_s: {description: source current, unit: A}
elements:
  - {type: current_source, name: I1, value: i_s, between: [ground, a]}
  - {type: resistor, name: R1, R: R, between: [a, ground]}
  - {type: inductor, name: L1, L: L, between: [a, ground]}
  - {type: capacitor, name: C1, C: C, between: [a, ground]}
outputs:
  v: {value: v_a, description: tank voltage (node a)}
  i_R: {value: i_R1, description: resistor current}
