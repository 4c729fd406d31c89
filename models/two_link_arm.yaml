# The two-link planar arm (Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, §7.4.2),
# by Lagrange's equations: two rigid links turning in a vertical plane, driven by a torque at
# each joint. q1 is link 1's angle from the horizontal, q2 link 2's angle relative to link 1.
name: two_link_arm
description: "Two-link planar arm in a vertical plane: a torque at each joint (Lagrange's equations)"
domain: rotational
boundary:
  includes: [link 1, link 2, joint torques, gravity]
  excludes: [motor dynamics, joint friction, payload, joint limits]
assumptions:
  - each link is a rigid body of mass m_i and inertia I_i about its centre of mass, which lies a distance lc_i from the link's joint on the line to the link's far end
  - link 1 turns about a fixed joint at the origin; link 2 about a joint at link 1's far end, a distance l1 from the origin
  - the joints are frictionless; the motion stays in one vertical plane, gravity along -y
parameters:
  m1: {description: mass of link 1, unit: kg}
  m2: {description: mass of link 2, unit: kg}
  l1: {description: length of link 1 (joint to joint), unit: m}
  lc1: {description: joint 1 to the centre of mass of link 1, unit: m}
  lc2: {description: joint 2 to the centre of mass of link 2, unit: m}
  I1: {description: inertia of link 1 about its centre of mass, unit: kg*m^2}
  I2: {description: inertia of link 2 about its centre of mass, unit: kg*m^2}
  g: {description: gravitational acceleration, unit: m/s^2, value: 9.81}
inputs:
  tau1: {description: torque at joint 1, unit: N*m}
  tau2: {description: "torque at joint 2 (on link 2, reacting on link 1)", unit: N*m}
coordinates:
  q1: {description: angle of link 1 from the horizontal, positive: counterclockwise, domain: rotational}
  q2: {description: angle of link 2 relative to link 1, positive: counterclockwise, domain: rotational}
bodies:
  link1: {mass: m1, inertia: I1, position: ["lc1*cos(q1)", "lc1*sin(q1)"], angle: q1}
  link2: {mass: m2, inertia: I2, position: ["l1*cos(q1) + lc2*cos(q1 + q2)", "l1*sin(q1) + lc2*sin(q1 + q2)"], angle: "q1 + q2"}
gravity: g
elements:
  - {type: torque, value: tau1, on: q1, label: joint 1 torque tau1}
  - {type: torque, value: tau2, on: q2, label: joint 2 torque tau2}
outputs:
  y1: q1
  y2: q2
