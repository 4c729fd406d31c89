# The armature-controlled DC motor driving a load through a gear (Nise §2.8, Ogata §3-3), in the
# textbook's state variables: the armature inductor current and the load speed. KVL around the
# armature's loop, L i_La' + R i_La + Ke n w = V, and the load's torque balance with the motor's
# inertia and friction reflected through the gear, (J_L + n^2 J_m) w' + (b_L + n^2 b_m) w =
# n Kt i_La.
name: dc_motor_element_states
description: "DC motor and gear-driven load in armature current and load speed (variables: element)"
domain: mixed
variables: element
objective: predict the load speed under the armature voltage
boundary:
  includes: [armature circuit, motor rotor, gear pair, load inertia, bearing friction]
  excludes: [amplifier dynamics, brush drop, magnetic saturation, gear backlash, shaft flexibility]
assumptions:
  - the armature has constant resistance R and inductance L
  - the field is constant, so the back emf is Ke theta_m' and the torque Kt i
  - the gear is ideal (rigid, no backlash, no loss), theta_m = n theta_L
  - rotor and load are rigid inertias with viscous bearing friction
parameters:
  R: {description: armature resistance, unit: ohm}
  L: {description: armature inductance, unit: H}
  Ke: {description: back-emf constant, unit: V*s/rad}
  Kt: {description: torque constant, unit: N*m/A}
  J_m: {description: rotor inertia, unit: kg*m^2}
  b_m: {description: rotor bearing friction, unit: N*m*s/rad}
  n: {description: gear ratio (motor turns per load turn)}
  J_L: {description: load inertia, unit: kg*m^2}
  b_L: {description: load bearing friction, unit: N*m*s/rad}
inputs:
  V: {description: armature voltage, unit: V}
coordinates:
  theta_m: {domain: rotational, body: rotor, inertia: J_m, velocity: w_m, description: rotor angle, positive: counterclockwise}
  theta_L: {domain: rotational, body: load, inertia: J_L, velocity: w, description: load angle, positive: clockwise}
elements:
  - {type: voltage_source, name: Va, value: V, between: [a, ground]}
  - {type: resistor, name: Ra, R: R, between: [a, b]}
  - {type: inductor, name: La, L: L, between: [b, c]}
  - {type: dc_motor, name: M, between: [c, ground], shaft: theta_m, Ke: Ke, Kt: Kt}
  - {type: rotational_damper, b: b_m, between: [theta_m, ground], label: rotor bearing b_m}
  - {type: gear, ratio: n, between: [theta_m, theta_L], keep: theta_L}
  - {type: rotational_damper, b: b_L, between: [theta_L, ground], label: load bearing b_L}
outputs:
  y: {value: w, description: load speed}
  i_a: {value: i_La, description: armature current}
  torque: {value: tau_M, description: motor torque}
