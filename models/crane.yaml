# The overhead crane (gantry crane): a trolley of mass M driven along its rail by a force F,
# with a load of mass m hanging from it on a cable of length l, by Lagrange's equations.
# theta is the swing angle of the cable from the downward vertical.
name: crane
description: "Overhead crane: a trolley with a hanging load (Lagrange's equations)"
domain: mixed
boundary:
  includes: [trolley, hanging load, rail friction, gravity]
  excludes: [hoisting (the cable length is fixed), cable stretch, drive dynamics, air drag]
assumptions:
  - the load is a point mass m on a massless, taut cable of fixed length l
  - the trolley moves on a level rail with viscous friction b
  - theta is the cable's angle from the downward vertical, positive when the load is ahead
parameters:
  M: {description: trolley mass, unit: kg}
  m: {description: load mass, unit: kg}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
  l: {description: cable length, unit: m}
  b: {description: rail friction coefficient, unit: N*s/m}
inputs:
  F: {description: drive force on the trolley, unit: N}
coordinates:
  x: {description: trolley position, positive: right, domain: translational}
  theta: {description: cable angle from the downward vertical, positive: counterclockwise (load to the right), domain: rotational}
bodies:
  trolley: {description: the trolley, mass: M, position: [x, 0]}
  load: {description: the hanging load, mass: m, position: ["x + l*sin(theta)", "-l*cos(theta)"]}
gravity: g
elements:
  - {type: damper, b: b, between: [x, ground], label: rail friction b}
  - {type: point_force, at: trolley, value: F, direction: [1, 0], label: drive force F}
outputs:
  y1: x
  y2: theta
  sway: "l*sin(theta)"
