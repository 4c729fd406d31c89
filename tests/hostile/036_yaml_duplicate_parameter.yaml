name: msd
parameters:
  m: {description: mass, unit: kg}
  b: {description: damping, unit: N*s/m}
  k: {description: stiffness, unit: N/m}
  k: {description: again}
inputs:
  u: {description: force, unit: N}
coordinates:
  q: {body: mass, inertia: m}
elements:
  - {type: spring, k: k, between: [q, ground]}
  - {type: damper, b: b, between: [q, ground]}
  - {type: force, value: u, on: q}
outputs:
  y: q
