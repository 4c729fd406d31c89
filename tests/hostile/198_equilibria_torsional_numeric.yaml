# Lecture 2, §7: the nonlinear pendulum J θ'' + b θ' + m g l sin θ = u (homework 3d's structure).
name: pendulum
description: "Damped pendulum driven by an applied torque (Lecture 2, §7)"
domain: rotational
boundary:
  includes: [rigid pendulum, pivot damping, gravity]
  excludes: [actuator dynamics, pivot friction other than viscous]
assumptions:
  - a rigid body of mass m swings about a fixed pivot; its centre of mass is at distance l
  - J is its inertia about the pivot; pivot damping is viscous with coefficient b
  - theta is measured from the downward vertical
parameters:
  J: {description: inertia about the pivot, unit: kg*m^2}
  b: {description: rotational damping coefficient, unit: N*m*s/rad}
  m: {description: mass, unit: kg}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
  k_theta: {description: torsional stiffness, unit: N*m/rad}
  l: {description: pivot to centre-of-mass distance, unit: m}
inputs:
  u: {description: applied torque, unit: N*m}
coordinates:
  theta: {body: pendulum, inertia: J, description: angle from the downward vertical, positive: counterclockwise}
elements:
  - {type: rotational_damper, b: b, between: [theta, ground]}
  - {type: torque, value: "-m*g*l*sin(theta)", on: theta, label: gravity torque}
  - {type: torque, value: u, on: theta, label: applied torque u}
  - {type: torsional_spring, k: k_theta, between: [theta, ground]}
outputs:
  y: theta
