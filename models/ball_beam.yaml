# The ball and beam (Hauser, Sastry and Kokotović 1992): a ball rolls without slipping along a
# beam that an input torque tau turns about its centre, by Lagrange's equations. r is the ball's
# position along the beam from the pivot, alpha the beam's angle from the horizontal.
name: ball_beam
description: "Ball and beam: a rolling ball on a beam turned by an input torque (Lagrange's equations)"
domain: mixed
boundary:
  includes: [beam, rolling ball, gravity]
  excludes: [motor dynamics, ball radius offset above the beam axis, rolling resistance, slip]
assumptions:
  - the ball (mass m, radius R, inertia J_b about its centre) rolls without slipping, so it turns through alpha - r/R
  - the ball's centre is taken on the beam's axis (the offset R above it is neglected)
  - the beam is a rigid body of inertia J about its pivot at its centre of mass
parameters:
  m: {description: ball mass, unit: kg}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
  R: {description: ball radius, unit: m}
  J_b: {description: ball inertia about its centre, unit: kg*m^2}
  m_beam: {description: beam mass (its centre stays at the pivot), unit: kg}
  J: {description: beam inertia about its pivot, unit: kg*m^2}
inputs:
  tau: {description: torque on the beam, unit: N*m}
coordinates:
  r: {description: ball position along the beam from the pivot, positive: towards the beam's raised end at alpha > 0, domain: translational}
  alpha: {description: beam angle from the horizontal, positive: counterclockwise, domain: rotational}
bodies:
  beam: {mass: m_beam, inertia: J, position: [0, 0], angle: alpha}
  ball: {mass: m, inertia: J_b, position: ["r*cos(alpha)", "r*sin(alpha)"], angle: "alpha - r/R"}
gravity: g
elements:
  - {type: torque, value: tau, on: alpha, label: input torque tau}
outputs:
  y: r
