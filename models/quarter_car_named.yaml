# Lecture 2, §2 (ride comfort): the quarter-car with its suspension spring and damper named,
# so that the suspension travel and forces are outputs (and answers) by the element's name.
name: quarter_car_named
description: "Quarter-car ride model with named suspension elements: travel delta_s, forces f_s and f_d"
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
  - {type: spring, k: k_s, between: [x_s, x_u], label: suspension spring, name: s}
  - {type: damper, b: b_s, between: [x_s, x_u], label: suspension damper, name: d}
  - {type: spring, k: k_t, between: [x_u, y_r], label: tire stiffness}
  - {type: force, value: u, on: x_s, label: actuator force on the body}
  - {type: force, value: u, on: x_u, direction: negative, label: actuator reaction on the wheel}
outputs:
  a_s: {value: "x_s''", description: body acceleration (ride comfort)}
  travel: {value: delta_s, description: suspension travel (the spring's stretch)}
  f_susp: {value: f_s + f_d, description: force the suspension carries (spring and damper)}
