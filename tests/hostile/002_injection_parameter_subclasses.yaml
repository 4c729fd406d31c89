name: msd
parameters:
  m: {description: mass, unit: kg}
  b: {description: damping, value: "().__class__.__bases__[0].__subclasses__()"}
  k: {description: stiffness, unit: N/m}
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
