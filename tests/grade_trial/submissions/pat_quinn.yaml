student: Pat Quinn
id: pquinn
p4:
  ode: "A*h_T1' + h_T1/R = q_in"
  order: 1
