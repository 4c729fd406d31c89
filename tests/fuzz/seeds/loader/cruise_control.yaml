# Lecture 2, §2: the longitudinal cruise-control model, Eq. (1).
name: cruise_control
description: "Vehicle speed under a commanded force and a signed disturbance (Lecture 2, Eq. 1)"
domain: translational
objective: predict the vehicle speed for cruise control
boundary:
  includes: [vehicle as one lumped mass, linearized resistive force]
  excludes: [suspension motion, tire deformation, engine combustion dynamics, structural vibration]
assumptions:
  - the vehicle is one rigid lumped mass moving along the road
  - the speed-dependent resistive force is approximated linearly as B v
  - road grade and wind enter as one signed disturbance force d
parameters:
  m: {description: vehicle mass, unit: kg}
  B: {description: linearized resistive coefficient, unit: N*s/m}
inputs:
  u: {description: commanded longitudinal force, unit: N}
disturbances:
  d: {description: "road-grade and wind disturbance force", unit: N}
reference:
  v_r: {description: desired speed, unit: m/s, tracks: y}
coordinates:
  x: {body: vehicle, inertia: m, description: position along the road, positive: forward, velocity: v}
elements:
  - {type: damper, b: B, between: [x, ground], label: resistive force}
  - {type: force, value: u, on: x, label: commanded force u}
  - {type: force, value: d, on: x, label: disturbance force d}
outputs:
  y: {value: v, description: vehicle speed}
