# Two interacting tanks drained through orifices (Ogata §4-2, Palm §7.5): the flow through each
# orifice is a sqrt(2 g Δh) (Torricelli), so A1 h1' = q_in - a1 sqrt(2 g (h1 - h2)) and
# A2 h2' = a1 sqrt(2 g (h1 - h2)) - a2 sqrt(2 g h2): nonlinear, and linearized about an
# operating level with `modelgen linearize models/two_tank.yaml --at h_T1=2 --at h_T2=1 --at q_in=Q`.
name: two_tank
description: "Two interacting tanks with orifices (liquid level, nonlinear; linearize at a level)"
domain: fluid
objective: predict the two levels under the inflow, and their small changes about a steady level
boundary:
  includes: [inflow, two tanks, orifice between them, outlet orifice]
  excludes: [inertia of the liquid, evaporation, overflow]
assumptions:
  - the liquid is incompressible; each tank has a constant cross-section
  - the flow through each orifice is turbulent, a sqrt(2 g Δh), with h1 > h2 > 0
parameters:
  A1: {description: cross-section of tank 1, unit: m^2}
  A2: {description: cross-section of tank 2, unit: m^2}
  a1: {description: effective area of the orifice between the tanks, unit: m^2}
  a2: {description: effective area of the outlet orifice, unit: m^2}
  g: {description: gravitational acceleration, unit: m/s^2}
inputs:
  q_in: {description: inflow to tank 1, unit: m^3/s}
elements:
  - {type: flow_source, name: Q1, value: q_in, between: [ground, t1]}
  - {type: tank, name: T1, A: A1, between: [t1, ground]}
  - {type: tank, name: T2, A: A2, between: [t2, ground]}
  - {type: orifice, name: O1, a: a1, g: g, between: [t1, t2]}
  - {type: orifice, name: O2, a: a2, g: g, between: [t2, ground]}
outputs:
  y: {value: h_t2, description: level in tank 2}
  q_out: {value: q_O2, description: outflow}
