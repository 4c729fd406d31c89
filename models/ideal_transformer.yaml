# An ideal transformer (turns ratio n = N2/N1) between a source with internal resistance and an
# RC load: the load sees the source as n v through n^2 R1 (the resistance reflected through the
# transformer), C v_o' + (1/R2 + 1/(n^2 R1)) v_o = v/(n R1).
name: ideal_transformer
description: "Ideal transformer: a source through R1 reflected onto an RC load (variables: node)"
domain: electrical
variables: node
objective: predict the load voltage and the primary current
boundary:
  includes: [voltage source with internal resistance, ideal transformer, load resistor and capacitor]
  excludes: [magnetizing inductance, leakage, core losses]
assumptions:
  - the transformer is ideal, v2 = n v1 and i1 = -n i2, with the dots at the first nodes
parameters:
  R1: {description: source resistance, unit: ohm}
  R2: {description: load resistance, unit: ohm}
  C: {description: load capacitance, unit: F}
  n: {description: turns ratio N2/N1}
inputs:
  v: {description: source voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: v, between: [in, ground]}
  - {type: resistor, name: Ra, R: R1, between: [in, p]}
  - {type: transformer, name: T1, primary: [p, ground], secondary: [o, ground], n: n}
  - {type: resistor, name: Rb, R: R2, between: [o, ground]}
  - {type: capacitor, name: C1, C: C, between: [o, ground]}
outputs:
  y: {value: v_o, description: load voltage}
  i_p: {value: i_T1, description: primary current}
