student: Cy Ames
id: cames
p4:
  odes: "A*h_T1' + h_T1/R = q_in"
  initial_conditions: "h_T1(0)"
  order: 1
