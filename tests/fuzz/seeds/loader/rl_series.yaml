# A loop without a capacitor is written in its current: L i' + R i = v (first order).
name: rl_series
description: "Series RL circuit: a first-order model in the loop current"
domain: electrical
objective: predict the current drawn from the source
boundary:
  includes: [voltage source, resistor, inductor]
  excludes: [wire resistance, core saturation]
assumptions:
  - the elements are ideal and lumped; R and L are constant
parameters:
  R: {description: resistance, unit: ohm}
  L: {description: inductance, unit: H}
inputs:
  v: {description: applied voltage, unit: V}
coordinates:
  q: {description: charge around the loop, positive: current out of the + terminal}
elements:
  - {type: voltage_source, name: V1, value: v, between: [a, ground]}
  - {type: resistor, name: R1, R: R, between: [a, b]}
  - {type: inductor, name: L1, L: L, between: [b, ground]}
outputs:
  y: {value: i_L1, description: inductor current}
