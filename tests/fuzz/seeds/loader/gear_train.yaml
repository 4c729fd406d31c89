# A gear pair reflects the motor-side inertia and friction to the load shaft by the square of the
# ratio: (J2 + n^2 J1) theta2'' + (b2 + n^2 b1) theta2' + k theta2 = n tau.
name: gear_train
description: "Gear train: a driven shaft and a load shaft tied by an ideal gear pair"
domain: rotational
objective: predict the load angle under the input torque
boundary:
  includes: [input shaft, gear pair, load shaft, load spring]
  excludes: [backlash, gear tooth flexibility, friction in the mesh]
assumptions:
  - the gears are ideal (no backlash, no slip, no losses, rigid teeth)
  - both shafts are rigid with viscous bearing friction
  - the load is held by a linear torsional spring
parameters:
  J1: {description: input shaft inertia, unit: kg*m^2}
  b1: {description: input shaft friction, unit: N*m*s/rad}
  J2: {description: load shaft inertia, unit: kg*m^2}
  b2: {description: load shaft friction, unit: N*m*s/rad}
  k: {description: load spring stiffness, unit: N*m/rad}
  n: {description: "gear ratio N2/N1 (theta1 = n theta2)"}
inputs:
  tau: {description: input torque, unit: N*m}
coordinates:
  theta1: {body: input shaft, inertia: J1, description: input shaft angle, positive: counterclockwise}
  theta2: {body: load shaft, inertia: J2, description: load shaft angle, positive: clockwise}
elements:
  - {type: torque, value: tau, on: theta1, label: input torque tau}
  - {type: rotational_damper, b: b1, between: [theta1, ground]}
  - {type: gear, ratio: n, between: [theta1, theta2], keep: theta2}
  - {type: rotational_damper, b: b2, between: [theta2, ground]}
  - {type: torsional_spring, k: k, between: [theta2, ground]}
outputs:
  y: {value: theta2, description: load angle}
