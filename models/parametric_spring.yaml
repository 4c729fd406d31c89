# A mass on a spring whose stiffness is pumped periodically (Mathieu's equation): the
# stiffness is a parameter defined by an expression of t, so the model is linear time-varying,
# m x'' + k(t) x = 0 with k(t) = k0 (1 + e cos(w t)). Answers may use k(t) or its definition.
name: parametric_spring
description: "Mass on a periodically pumped spring (Mathieu's equation)"
domain: translational
objective: predict the motion of the mass under the pumped stiffness
assumptions:
  - the mass is rigid and moves horizontally only
  - the stiffness varies as k0 (1 + e cos(w t)); no damping
parameters:
  m: {description: mass, unit: kg}
  k0: {description: mean stiffness, unit: N/m}
  e: {description: relative pumping depth, positive: false}
  w: {description: pumping frequency, unit: rad/s}
  k: {description: pumped stiffness, unit: N/m, value: "k0*(1 + e*cos(w*t))"}
coordinates:
  x: {body: mass, inertia: m, description: displacement of the mass, positive: right}
elements:
  - {type: spring, k: k, between: [x, ground], label: pumped spring}
outputs:
  y: {value: x, description: position of the mass}
