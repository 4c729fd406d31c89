# The double pendulum: two point masses on massless rods, hinged in series from a fixed
# pivot, by Lagrange's equations. Both angles are measured from the downward vertical.
name: double_pendulum
description: "Double pendulum: two bobs on rigid rods (Lagrange's equations)"
domain: rotational
boundary:
  includes: [two bobs, gravity]
  excludes: [rod mass, hinge friction, air drag]
assumptions:
  - the bobs are point masses m1, m2 on massless rigid rods of lengths l1, l2
  - the hinges are frictionless; the motion stays in one vertical plane
  - theta1 and theta2 are the rods' angles from the downward vertical, counterclockwise
parameters:
  m1: {description: first bob mass, unit: kg}
  m2: {description: second bob mass, unit: kg}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
  l1: {description: first rod length, unit: m}
  l2: {description: second rod length, unit: m}
inputs:
  u: {description: torque at the fixed pivot, unit: N*m}
coordinates:
  theta1: {description: first rod angle from the downward vertical, positive: counterclockwise, domain: rotational}
  theta2: {description: second rod angle from the downward vertical, positive: counterclockwise, domain: rotational}
bodies:
  bob1: {mass: m1, position: ["l1*sin(theta1)", "-l1*cos(theta1)"]}
  bob2: {mass: m2, position: ["l1*sin(theta1) + l2*sin(theta2)", "-l1*cos(theta1) - l2*cos(theta2)"]}
gravity: g
elements:
  - {type: torque, value: u, on: theta1, label: pivot torque u}
outputs:
  y1: theta1
  y2: theta2
