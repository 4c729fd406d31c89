student: Tess Wong
id: twong
p4:
  ode: "A*h_T1' + R*h_T1 = q_in"
  order: 1
  classification: LTI
  state: "x1' = -R*x1/A + q_in/A"
  A: "[[-R/A]]"
  B: "[[1/A]]"
  C: "[[1]]"
  D: "[[0]]"
