# A tank draining through an orifice (Torricelli): A h' = q - a sqrt(2 g h). The outflow is
# smooth where h > 0 but not differentiable at h = 0, where its slope is unbounded:
# linearize about a level h0 > 0.
name: draining_tank
description: "A tank draining through an orifice: A h' = q - a sqrt(2 g h) (given as an equation)"
domain: generic
objective: predict the liquid level under an inflow, for linearization about a level h0 > 0
boundary:
  includes: [tank, orifice]
  excludes: [pipe dynamics, valve dynamics]
assumptions:
  - the tank has a constant cross-section A
  - the outflow obeys Torricelli's law, a sqrt(2 g h), with a the effective orifice area
  - the liquid is incompressible
parameters:
  A: {description: tank cross-section, unit: m^2}
  a: {description: effective orifice area, unit: m^2}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
inputs:
  q: {description: inflow rate, unit: m^3/s}
coordinates:
  h: {description: liquid level above the orifice, unit: m}
equations:
  - "A*h' = q - a*sqrt(2*g*h)"
outputs:
  y: {value: h, description: liquid level}
