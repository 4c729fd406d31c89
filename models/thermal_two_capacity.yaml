# Two bodies heated in a room (Ogata §4-5, Palm §7.3): a heater warms body 1, which loses heat
# to body 2 through R12 and to the ambient through R1; body 2 loses heat to the ambient
# through R2. The same graph as an RC circuit, temperature for voltage and heat flow for
# current: C1 T1' = q_h - (T1 - T2)/R12 - (T1 - T_a)/R1 and C2 T2' = (T1 - T2)/R12 - (T2 - T_a)/R2.
name: thermal_two_capacity
description: "Two thermal capacitances heated through thermal resistances (a thermal network)"
domain: thermal
objective: predict the two body temperatures under the heater and the ambient temperature
boundary:
  includes: [heater, two bodies, conduction between them, convection to the ambient]
  excludes: [radiation, temperature gradients inside each body]
assumptions:
  - each body has one uniform temperature (lumped); its heat capacity is constant
  - heat flows through each resistance in proportion to the temperature difference
parameters:
  C1: {description: heat capacity of body 1, unit: J/K}
  C2: {description: heat capacity of body 2, unit: J/K}
  R1: {description: convection resistance of body 1 to the ambient, unit: K/W}
  R2: {description: convection resistance of body 2 to the ambient, unit: K/W}
  R12: {description: conduction resistance between the bodies, unit: K/W}
inputs:
  q_h: {description: heater power, unit: W}
disturbances:
  T_a: {description: ambient temperature, unit: K}
elements:
  - {type: heat_source, name: H, value: q_h, between: [ground, b1]}
  - {type: temperature_source, name: Ta, value: T_a, between: [amb, ground]}
  - {type: thermal_capacitance, name: Cb1, C: C1, between: [b1, ground]}
  - {type: thermal_capacitance, name: Cb2, C: C2, between: [b2, ground]}
  - {type: thermal_resistance, name: R_12, R: R12, between: [b1, b2]}
  - {type: thermal_resistance, name: R_1, R: R1, between: [b1, amb]}
  - {type: thermal_resistance, name: R_2, R: R2, between: [b2, amb]}
outputs:
  y: {value: T_b2, description: temperature of body 2}
  q_loss: {value: q_R_1, description: heat lost by body 1 to the ambient}
