student: Dee Fox
id: dfox
p1:
  C: "[[0, 0, 1, 0]]"
  D: "[[1]]"
p2:
  C: "[[0, 1]]"
p3:
  states: "x1 = theta_m, x2 = theta_m'"
  C: "[[N, 0]]"
p4:
  C: "[[1/(A*R)]]"
