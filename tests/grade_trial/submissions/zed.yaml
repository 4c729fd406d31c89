p4:
  ode: ["A*h_T1' + h_T1/R = q_in", "A*h_T1' + h_T1/R = q_in"]
  state: ["x1' = -x1/(A*R) + q_in/A", "x1' = -x1/(A*R)+q_in/A"]
