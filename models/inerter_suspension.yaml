# Lecture 2, Table 2 extended: the inerter (M. C. Smith, 2002), the mechanical twin of a capacitor
# whose two terminals are both free. Its force is proportional to the relative acceleration of
# its ends, F = b_i (x_s'' - x_u''), as a spring's is to the relative displacement and a
# damper's to the relative velocity. Here it sits in a quarter-car suspension beside the spring
# and the damper.
name: inerter_suspension
description: "Quarter-car suspension with an inerter: spring, damper and inerter between body and wheel"
domain: translational
objective: see how an inerter between body and wheel changes the ride model (Lecture 2, Table 2 and the quarter-car of §2)
boundary:
  includes: [sprung mass (a quarter of the body), unsprung mass (wheel), suspension spring, damper and inerter, tire stiffness]
  excludes: [tire damping, active suspension force, pitch and roll, inerter friction and backlash]
assumptions:
  - both masses move vertically only; displacements are measured from static equilibrium, so gravity cancels
  - spring, damper and inerter are linear and ideal; the inerter's flywheel has no losses
  - the tire is a linear spring that never leaves the road; the road height y_r is a prescribed motion (a disturbance)
parameters:
  m_s: {description: sprung mass, unit: kg}
  m_u: {description: unsprung mass, unit: kg}
  k_s: {description: suspension stiffness, unit: N/m}
  b_s: {description: suspension damping, unit: N*s/m}
  b_i: {description: inertance of the suspension inerter, unit: kg}
  k_t: {description: tire stiffness, unit: N/m}
disturbances:
  y_r: {description: road height under the tire, unit: m}
coordinates:
  x_s: {body: sprung mass, inertia: m_s, description: body displacement from equilibrium, positive: up}
  x_u: {body: unsprung mass, inertia: m_u, description: wheel displacement from equilibrium, positive: up}
elements:
  - {type: spring, k: k_s, between: [x_s, x_u], label: suspension spring}
  - {type: damper, b: b_s, between: [x_s, x_u], label: suspension damper}
  - {type: inerter, b: b_i, between: [x_s, x_u], label: suspension inerter}
  - {type: spring, k: k_t, between: [x_u, y_r], label: tire stiffness}
outputs:
  s: {value: x_s - x_u, description: suspension travel}
