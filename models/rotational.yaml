# Lecture 2, Eq. (15) and homework 1: inertia, torsional spring and rotational damper.
name: rotational
description: "Rotational inertia with torsional spring and viscous damper (Eq. 15, homework 1)"
domain: rotational
boundary:
  includes: [rotor inertia, torsional spring to ground, rotational damper to ground]
  excludes: [actuator dynamics, bearing friction other than viscous]
assumptions:
  - a rigid rotor of inertia J turns about a fixed axis
  - the torsional spring is linear (k_theta) and the damper viscous (b_theta)
  - theta is measured from the spring's unstretched position
parameters:
  J: {description: rotational inertia, unit: kg*m^2}
  b_theta: {description: rotational damping coefficient, unit: N*m*s/rad}
  k_theta: {description: torsional stiffness, unit: N*m/rad}
inputs:
  tau: {description: applied torque, unit: N*m}
coordinates:
  theta: {body: rotor, inertia: J, description: angular displacement, positive: counterclockwise}
elements:
  - {type: torsional_spring, k: k_theta, between: [theta, ground]}
  - {type: rotational_damper, b: b_theta, between: [theta, ground]}
  - {type: torque, value: tau, on: theta, label: applied torque}
outputs:
  y: theta
