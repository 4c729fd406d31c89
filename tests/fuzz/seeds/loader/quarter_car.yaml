# Lecture 2, §2 (ride comfort): a quarter-car with suspension and tire, driven by the road.
name: quarter_car
description: "Quarter-car ride model: sprung and unsprung masses over a road profile"
domain: translational
objective: predict body motion and suspension travel for ride comfort (the question after Eq. 1)
boundary:
  includes: [sprung mass (a quarter of the body), unsprung mass (wheel), suspension spring and damper, tire stiffness, active suspension force]
  excludes: [tire damping, pitch and roll, engine, longitudinal dynamics]
assumptions:
  - both masses move vertically only; displacements are measured from static equilibrium, so gravity cancels
  - suspension spring and damper are linear; the tire is a linear spring that never leaves the road
  - the road height y_r under the tire is a prescribed motion (a disturbance)
parameters:
  m_s: {description: sprung mass, unit: kg}
  m_u: {description: unsprung mass, unit: kg}
  k_s: {description: suspension stiffness, unit: N/m}
  b_s: {description: suspension damping, unit: N*s/m}
  k_t: {description: tire stiffness, unit: N/m}
inputs:
  u: {description: active suspension force (pushes the body up and the wheel down), unit: N}
disturbances:
  y_r: {description: road height under the tire, unit: m}
coordinates:
  x_s: {body: sprung mass, inertia: m_s, description: body displacement from equilibrium, positive: up}
  x_u: {body: unsprung mass, inertia: m_u, description: wheel displacement from equilibrium, positive: up}
elements:
  - {type: spring, k: k_s, between: [x_s, x_u], label: suspension spring}
  - {type: damper, b: b_s, between: [x_s, x_u], label: suspension damper}
  - {type: spring, k: k_t, between: [x_u, y_r], label: tire stiffness}
  - {type: force, value: u, on: x_s, label: actuator force on the body}
  - {type: force, value: u, on: x_u, direction: negative, label: actuator reaction on the wheel}
outputs:
  a_s: {value: "x_s''", description: body acceleration (ride comfort)}
  s: {value: x_s - x_u, description: suspension travel}
