# The inverted pendulum on a cart (Ogata, Modern Control Engineering, §3-5; Åström & Murray,
# Feedback Systems, Example 2.1), by Lagrange's equations: a cart of mass M on a level track
# with viscous friction b, pushed by a force F; a point mass m on a massless rod of length l,
# hinged on the cart. theta is measured from the upright, positive when the bob leans right.
name: cart_pendulum
description: "Inverted pendulum on a cart: force input, cart friction (Lagrange's equations)"
domain: mixed
boundary:
  includes: [cart, pendulum bob, cart friction, gravity]
  excludes: [motor dynamics, hinge friction, rod mass, track ends]
assumptions:
  - the cart moves along a level track; the pendulum swings in the vertical plane of the track
  - the bob is a point mass m at distance l from the hinge; the rod is massless and rigid
  - the track's friction on the cart is viscous with coefficient b; the hinge has no friction
  - theta is measured from the upward vertical, positive when the bob is right of the hinge
parameters:
  M: {description: cart mass, unit: kg}
  m: {description: bob mass, unit: kg}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
  l: {description: hinge to bob distance, unit: m}
  b: {description: cart friction coefficient, unit: N*s/m}
inputs:
  F: {description: force on the cart, unit: N}
coordinates:
  x: {description: cart position, positive: right, domain: translational}
  theta: {description: pendulum angle from the upward vertical, positive: clockwise (bob to the right), domain: rotational}
bodies:
  cart: {description: the cart, mass: M, position: [x, 0]}
  bob: {description: the pendulum bob, mass: m, position: ["x + l*sin(theta)", "l*cos(theta)"]}
gravity: g
elements:
  - {type: damper, b: b, between: [x, ground], label: cart friction b}
  - {type: point_force, at: cart, value: F, direction: [1, 0], label: applied force F}
outputs:
  y1: x
  y2: theta
mistakes:
  - answer: "(M + m)*x'' + m*l*sin(theta)*theta'' - m*l*sin(theta)*theta'^2 + b*x' = F"
    feedback: "cos vs sin: the bob's horizontal position x + l sin(θ) moves at x' + l cos(θ) θ', so the coupling term is m l cos(θ) θ''"
  - answer: "(M + m)*x'' + m*l*cos(theta)*theta'' + b*x' = F"
    feedback: "the centripetal term -m l sin(θ) θ'^2 is missing: differentiate the bob's velocity l cos(θ) θ' by the product rule"
  - answer: "m*l^2*theta'' + m*l*cos(theta)*x'' + m*g*l*sin(theta) = 0"
    feedback: "the sign of gravity: measured from the upright, gravity tips the pendulum further over (V = m g l cos(θ)), so its term is -m g l sin(θ)"
