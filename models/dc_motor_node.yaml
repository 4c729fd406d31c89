# A DC motor driving a cart through a rack and pinion, written by nodal analysis: the node
# voltages of the armature circuit (the motor terminal at node c) and the armature inductor
# current are the circuit's variables; KCL at each node, the inductor's law L i_La' = v_b - v_c,
# and the motor fixing v_c = Ke theta' give L i_La' + R i_La + (Ke/r) v = V, and the cart with
# the pinion's inertia reflected, (m + J/r^2) v' + b v = (Kt/r) i_La.
name: dc_motor_node
description: "DC motor driving a cart by rack and pinion, in node voltages and the inductor current (variables: node)"
domain: mixed
variables: node
objective: predict the cart speed and the motor terminal voltage under the supply voltage
boundary:
  includes: [supply, armature circuit, motor rotor and pinion, rack, cart, rolling friction]
  excludes: [amplifier dynamics, brush drop, magnetic saturation, backlash, wheel slip]
assumptions:
  - the armature has constant resistance R and inductance L
  - the field is constant, so the back emf is Ke theta' and the torque Kt i
  - the rack and pinion are rigid and ideal, x = r theta
  - the cart's friction is viscous with coefficient b
parameters:
  R: {description: armature resistance, unit: ohm}
  L: {description: armature inductance, unit: H}
  Ke: {description: back-emf constant, unit: V*s/rad}
  Kt: {description: torque constant, unit: N*m/A}
  J: {description: rotor and pinion inertia, unit: kg*m^2}
  r: {description: pinion pitch radius, unit: m}
  m: {description: cart mass, unit: kg}
  b: {description: cart friction coefficient, unit: N*s/m}
inputs:
  V: {description: supply voltage, unit: V}
disturbances:
  F_d: {description: force opposing the cart, unit: N}
coordinates:
  theta: {domain: rotational, body: rotor and pinion, inertia: J, description: pinion angle, positive: counterclockwise}
  x: {domain: translational, body: cart, inertia: m, velocity: v, description: cart position, positive: right}
elements:
  - {type: voltage_source, name: Vs, value: V, between: [a, ground]}
  - {type: resistor, name: Ra, R: R, between: [a, b]}
  - {type: inductor, name: La, L: L, between: [b, c]}
  - {type: dc_motor, name: M, between: [c, ground], shaft: theta, Ke: Ke, Kt: Kt}
  - {type: rack_and_pinion, radius: r, between: [theta, x], keep: x}
  - {type: damper, b: b, between: [x, ground]}
  - {type: force, value: F_d, on: x, direction: negative, label: opposing force F_d}
outputs:
  y: {value: v, description: cart speed}
  v_motor: {value: v_c, description: motor terminal voltage}
  i_a: {value: i_La, description: armature current}
