# A vehicle with quadratic aerodynamic drag: c v|v| is nonlinear but continuously
# differentiable (its slope 2 c |v| is continuous), so the model is smooth and can be
# linearized even at v = 0.
name: quadratic_drag
description: "A vehicle with quadratic drag 1/2 rho Cd A v|v|: nonlinear, smooth (C1 at v = 0)"
domain: translational
objective: predict the speed of a vehicle under thrust against aerodynamic drag
boundary:
  includes: [vehicle, aerodynamic drag]
  excludes: [rolling resistance, road grade, engine dynamics]
assumptions:
  - the vehicle is a lumped mass m moving along a straight road
  - the drag force is c v|v| with c = rho Cd A/2, opposing the motion in either direction
parameters:
  m: {description: vehicle mass, unit: kg}
  c: {description: "drag constant rho Cd A/2", unit: kg/m}
inputs:
  u: {description: thrust force, unit: N}
coordinates:
  x: {body: vehicle, inertia: m, description: position along the road, positive: forward, velocity: v}
elements:
  - {type: damper, law: "c*delta'*abs(delta')", between: [x, ground], label: quadratic drag c v|v|}
  - {type: force, value: u, on: x, label: thrust u}
outputs:
  y: {value: v, description: speed}
