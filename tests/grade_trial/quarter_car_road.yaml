# A passive quarter-car driven by the road height: body and wheel masses, suspension spring and
# damper, tyre stiffness.
name: quarter_car_road
description: "Passive quarter-car driven by the road height (two masses, tyre stiffness)"
domain: translational
objective: predict the body's vertical motion under a road profile
boundary:
  includes: [body mass, wheel mass, suspension spring, suspension damper, tyre stiffness]
  excludes: [tyre damping, pitch and roll]
assumptions:
  - both masses move vertically only, measured from static equilibrium (gravity cancels)
  - the springs and damper are linear; the tyre never leaves the road
parameters:
  M: {description: body (sprung) mass, unit: kg}
  m: {description: wheel (unsprung) mass, unit: kg}
  k: {description: suspension stiffness, unit: N/m}
  c: {description: suspension damping, unit: N*s/m}
  k_t: {description: tyre stiffness, unit: N/m}
inputs:
  r: {description: road height under the tyre, unit: m}
coordinates:
  z_b: {body: body, inertia: M, description: body displacement, positive: up}
  z_w: {body: wheel, inertia: m, description: wheel displacement, positive: up}
elements:
  - {type: spring, k: k, between: [z_b, z_w], label: suspension spring}
  - {type: damper, b: c, between: [z_b, z_w], label: suspension damper}
  - {type: spring, k: k_t, between: [z_w, r], label: tyre}
outputs:
  y: {value: z_b, description: body displacement}
