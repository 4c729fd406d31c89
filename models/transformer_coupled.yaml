# Two magnetically coupled coils (a transformer with leakage, Nise §2.4, Dorf & Bishop
# Table 2.5): the mutual inductance M enters both loops, L1 i1' + M i2' + R1 i1 = v and
# M i1' + L2 i2' + R2 i2 + v_C = 0, so the inductor currents' derivatives are coupled (a full
# mass matrix); the secondary charges a load capacitor. Dots at the first node of each coil.
name: transformer_coupled
description: "Magnetically coupled coils (mutual inductance M) charging a load capacitor"
domain: electrical
variables: element
objective: predict the load voltage and the secondary current
boundary:
  includes: [voltage source, two coupled coils with their resistances, load capacitor]
  excludes: [core losses, winding capacitance, saturation]
assumptions:
  - the coils are linear and M is constant, M^2 < L1 L2 (not perfectly coupled)
  - the dots sit at the first node of each coil
parameters:
  R1: {description: primary resistance, unit: ohm}
  R2: {description: secondary resistance, unit: ohm}
  L1: {description: primary inductance, unit: H}
  L2: {description: secondary inductance, unit: H}
  M: {description: mutual inductance, unit: H}
  C: {description: load capacitance, unit: F}
inputs:
  v: {description: source voltage, unit: V}
elements:
  - {type: voltage_source, name: V1, value: v, between: [in, ground]}
  - {type: resistor, name: Rp, R: R1, between: [in, p]}
  - {type: inductor, name: Lp, L: L1, between: [p, ground]}
  - {type: inductor, name: Ls, L: L2, between: [s, ground]}
  - {type: mutual_inductance, name: K1, inductors: [Lp, Ls], M: M}
  - {type: resistor, name: Rs, R: R2, between: [s, o]}
  - {type: capacitor, name: Cl, C: C, between: [o, ground]}
outputs:
  y: {value: v_o, description: load voltage}
  i2: {value: i_Ls, description: secondary coil current}
