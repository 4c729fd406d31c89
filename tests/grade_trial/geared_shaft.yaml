# A motor shaft driving a load through a gear of ratio N (motor turns per load turn); the load
# is held by a torsional spring. In the motor angle: (J_m + J_L/N^2) theta_m'' + B_m theta_m'
# + (K_L/N^2) theta_m = T.
name: geared_shaft
description: "Motor shaft, gear ratio N, load inertia on a torsional spring (motor angle kept)"
domain: rotational
objective: predict the load angle under the motor torque
boundary:
  includes: [motor rotor, bearing friction, gear pair, load inertia, load spring]
  excludes: [backlash, shaft flexibility]
assumptions:
  - the gear is ideal, theta_m = N theta_L
  - rigid rotor and load; viscous friction on the motor bearing only
parameters:
  J_m: {description: motor inertia, unit: kg*m^2}
  B_m: {description: motor bearing friction, unit: N*m*s/rad}
  J_L: {description: load inertia, unit: kg*m^2}
  K_L: {description: load spring stiffness, unit: N*m/rad}
  N: {description: gear ratio (motor turns per load turn)}
inputs:
  T: {description: motor torque, unit: N*m}
coordinates:
  theta_m: {body: rotor, inertia: J_m, description: motor angle, positive: counterclockwise}
  theta_L: {body: load, inertia: J_L, description: load angle, positive: counterclockwise}
elements:
  - {type: torque, value: T, on: theta_m, label: motor torque}
  - {type: rotational_damper, b: B_m, between: [theta_m, ground], label: motor bearing}
  - {type: gear, ratio: N, between: [theta_m, theta_L], keep: theta_m}
  - {type: torsional_spring, k: K_L, between: [theta_L, ground], label: load spring}
outputs:
  y: {value: theta_L, description: load angle}
