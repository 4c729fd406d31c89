# A diode charging a capacitor with a resistive load (the peak detector of a half-wave
# rectifier; Hambley §10, Sedra & Smith §4), by nodal analysis: the diode's Shockley law
# i = Is (exp(v/VT) - 1) gives its current from its voltage, so KCL at the capacitor's node
# reads C v_b' + v_b/R = Is (exp((u - v_b)/VT) - 1). The loop method needs the diode's voltage
# from its current instead, and refuses (the capacitor's loop has no inductor).
name: diode_rc_node
description: "Diode peak detector: a Shockley diode charging an RC load (variables: node)"
domain: electrical
variables: node
objective: predict the capacitor voltage and the diode current under the source voltage
boundary:
  includes: [voltage source, diode, hold capacitor, load resistor]
  excludes: [diode capacitance, series resistance of the diode, source impedance]
assumptions:
  - the diode follows the Shockley law with saturation current Is and thermal voltage VT
  - the capacitor and the load resistor are linear
parameters:
  Is: {description: diode saturation current, unit: A}
  VT: {description: thermal voltage (n k T/q), unit: V}
  C: {description: hold capacitance, unit: F}
  R: {description: load resistance, unit: ohm}
inputs:
  u: {description: source voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: u, between: [a, ground]}
  - {type: resistor, name: D1, current_law: "Is*(exp(delta/VT) - 1)", between: [a, b]}
  - {type: capacitor, name: C1, C: C, between: [b, ground]}
  - {type: resistor, name: R1, R: R, between: [b, ground]}
outputs:
  y: {value: v_b, description: capacitor voltage}
  i_d: {value: i_D1, description: diode current}
