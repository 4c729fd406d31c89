student: Sam Cole
id: scole
p3:
  ode: "(J_m + J_L)*theta_m'' + B_m*theta_m' + K_L*theta_m = T"
  order: 2
  classification: LTI
  state:
    - "x1' = x2"
    - "x2' = (T - B_m*x2 - K_L*x1)/(J_m + J_L)"
  A: "[[0, 1], [-K_L/(J_m + J_L), -B_m/(J_m + J_L)]]"
  B: "[[0], [1/(J_m + J_L)]]"
  C: "[[1, 0]]"
  D: "[[0]]"
