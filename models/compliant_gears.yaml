# Compliant shafts on both sides of a massless gear pair, J1 -k1- gears -k2- J2: the gears'
# angles are massless points, so the two shafts act as one spring seen through the ratio.
name: compliant_gears
description: "Motor and load joined by compliant shafts through a massless gear pair (J1 -k1- gears -k2- J2)"
domain: rotational
objective: predict the load angle when both shafts twist and the gears have no inertia
boundary:
  includes: [motor inertia, input shaft, gear pair, output shaft, load inertia, load bearing]
  excludes: [gear inertia, backlash, gear losses]
assumptions:
  - the gears are ideal and massless; theta_a = n theta_b (a gear pair turns the other way, so theta_b counts clockwise)
  - the shafts are linear torsional springs k1 and k2
  - the load turns in a viscous bearing b2
parameters:
  J1: {description: motor inertia, unit: kg*m^2}
  J2: {description: load inertia, unit: kg*m^2}
  k1: {description: input shaft stiffness, unit: N*m/rad}
  k2: {description: output shaft stiffness, unit: N*m/rad}
  n: {description: gear ratio N2/N1, unit: "1"}
  b2: {description: load bearing damping, unit: N*m*s/rad}
inputs:
  tau: {description: motor torque, unit: N*m}
coordinates:
  theta1: {body: motor, inertia: J1, description: motor angle, positive: counterclockwise}
  theta_a: {body: gear 1, description: angle of the driving gear, positive: counterclockwise}
  theta_b: {body: gear 2, description: angle of the driven gear, positive: clockwise}
  theta2: {body: load, inertia: J2, description: load angle, positive: clockwise}
elements:
  - {type: torsional_spring, k: k1, between: [theta1, theta_a], label: input shaft k1}
  - {type: gear, ratio: n, between: [theta_a, theta_b]}
  - {type: torsional_spring, k: k2, between: [theta_b, theta2], label: output shaft k2}
  - {type: rotational_damper, b: b2, between: [theta2, ground], label: load bearing b2}
  - {type: torque, value: tau, on: theta1, label: motor torque tau}
outputs:
  y: {value: theta2, description: load angle}
