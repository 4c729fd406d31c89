name: tank
description: a draining tank, A h' = q_in - a sqrt(2 g h)
parameters:
  A: {value: 1}
  a: {value: 0.1}
  g: {value: 9.81}
inputs:
  q_in: {unit: m^3/s}
coordinates:
  h: {description: level, unit: m}
equations:
  - "A*h' = q_in - a*sqrt(2*g*h)"
outputs:
  y: h
