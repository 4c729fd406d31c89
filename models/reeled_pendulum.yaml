# A pendulum reeled in (or paid out): a bob hanging on a cable whose length l(t) a winch sets,
# by Lagrange's equations. The moving length gives the term 2 m l l' θ' that a 1-D model
# m l(t)^2 θ'' misses: the rate of change of the angular momentum m l^2 θ'.
name: reeled_pendulum
description: "Pendulum on a cable of changing length l(t) (Lagrange's equations, time-varying)"
domain: rotational
boundary:
  includes: [bob, cable of prescribed length, gravity, pivot damping]
  excludes: [winch dynamics, cable mass and stretch]
assumptions:
  - the bob is a point mass m; the cable is massless and taut, its length l(t) prescribed
  - the pivot damping is viscous, b times the swing rate
  - theta is the cable's angle from the downward vertical, counterclockwise
parameters:
  m: {description: bob mass, unit: kg}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
  l: {description: cable length set by the winch, unit: m, time_varying: true}
  b: {description: pivot damping coefficient, unit: N*m*s/rad}
inputs:
  u: {description: torque about the pivot, unit: N*m}
coordinates:
  theta: {description: cable angle from the downward vertical, positive: counterclockwise, domain: rotational}
bodies:
  bob: {mass: m, position: ["l*sin(theta)", "-l*cos(theta)"]}
gravity: g
elements:
  - {type: rotational_damper, b: b, between: [theta, ground], label: pivot damping b}
  - {type: torque, value: u, on: theta, label: applied torque u}
outputs:
  y: theta
