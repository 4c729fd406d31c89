# A pendulum whose pivot is moved: the support slides along a horizontal rail at a prescribed
# position s(t) (a shaker, a hand balancing a stick), by Lagrange's equations. The support's
# motion enters only through its acceleration s'': u = [s, s''] with a column of zeros for s,
# and the linearization at the hanging position is m l^2 θ'' + b θ' + m g l θ = -m l s''.
name: driven_pivot
description: "Pendulum on a moving support: the pivot's position s(t) is the input (Lagrange's equations)"
domain: mixed
boundary:
  includes: [bob, rod, gravity, pivot damping, the support's prescribed motion]
  excludes: [the actuator that moves the support, rod mass]
assumptions:
  - the bob is a point mass m on a massless rigid rod of length l
  - the support moves along a horizontal line, its position s(t) prescribed whatever the load
  - the pivot damping is viscous, b times the swing rate
parameters:
  m: {description: bob mass, unit: kg}
  l: {description: rod length, unit: m}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
  b: {description: pivot damping coefficient, unit: N*m*s/rad}
inputs:
  s: {description: position of the support along the rail, unit: m}
coordinates:
  theta: {description: rod angle from the downward vertical, positive: counterclockwise, domain: rotational}
bodies:
  bob: {mass: m, position: ["s + l*sin(theta)", "-l*cos(theta)"]}
gravity: g
elements:
  - {type: rotational_damper, b: b, between: [theta, ground], label: pivot damping b}
outputs:
  y: theta
