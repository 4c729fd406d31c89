# Lecture 2, §7: a first-order model given directly as an ODE, Eq. (11).
name: first_order
description: "First-order lag T y' + y = K u (Lecture 2, Eq. 11)"
domain: generic
assumptions:
  - T > 0 is a time constant and K a static gain, both constant
parameters:
  T: {description: time constant, unit: s}
  K: {description: static gain}
inputs:
  u: {description: input}
coordinates:
  y: {description: output variable}
equations:
  - "T*y' + y = K*u"
outputs:
  y: y
