name: powlaw
parameters:
  m: {}
  k: {}
  n: {}
coordinates:
  q: {body: mass, inertia: m}
elements:
  - {type: spring, law: "k*delta^n", between: [q, ground]}
