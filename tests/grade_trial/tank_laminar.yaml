# A liquid-level tank with a laminar outlet: A h_T1' = q_in - h_T1/R, the outflow measured.
name: tank_laminar
description: "Liquid-level tank with a laminar outlet resistance"
domain: fluid
objective: predict the level and the outflow under the inflow
boundary:
  includes: [inflow, tank, outlet pipe]
  excludes: [liquid inertia, evaporation]
assumptions:
  - incompressible liquid; constant cross-section A
  - laminar outlet flow, q = h/R
parameters:
  A: {description: tank cross-section, unit: m^2}
  R: {description: outlet resistance, unit: s/m^2}
inputs:
  q_in: {description: inflow, unit: m^3/s}
elements:
  - {type: flow_source, name: Q1, value: q_in, between: [ground, t]}
  - {type: tank, name: T1, A: A, between: [t, ground]}
  - {type: laminar_resistance, name: R1, R: R, between: [t, ground]}
outputs:
  q_out: {value: q_R1, description: outflow}
