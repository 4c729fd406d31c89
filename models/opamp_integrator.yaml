# The inverting integrator (an ideal op-amp with a capacitor in its feedback path), the
# realisation of an integral controller: the virtual short holds the inverting input at ground,
# no current enters it, so the input current u/R charges C: R C v_out' = -u.
name: opamp_integrator
description: "Op-amp integrator: R C v_out' = -u with an ideal op-amp (variables: node)"
domain: electrical
variables: node
objective: predict the output voltage of an integral controller
boundary:
  includes: [input voltage, input resistor, feedback capacitor, ideal op-amp]
  excludes: [op-amp saturation, offset voltage and bias currents, output load]
assumptions:
  - the op-amp is ideal (infinite gain, no input current) and does not saturate
  - the capacitor starts uncharged unless an initial condition says otherwise
parameters:
  R: {description: input resistance, unit: ohm}
  C: {description: feedback capacitance, unit: F}
inputs:
  u: {description: input voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: u, between: [in, ground]}
  - {type: resistor, name: R1, R: R, between: [in, n]}
  - {type: capacitor, name: C1, C: C, between: [n, out]}
  - {type: opamp, name: U1, inputs: [ground, n], output: [out, ground]}
outputs:
  y: {value: v_out, description: output voltage}
  i_o: {value: i_U1, description: current the op-amp delivers into the output node}
