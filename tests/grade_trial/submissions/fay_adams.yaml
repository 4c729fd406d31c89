student: Fay Adams
id: fadams
p1:
  ode:
    - "M*z_b'' + c*(z_b' - z_w') - k*(z_b - z_w) = 0"
    - "m*z_w'' + c*(z_w' - z_b') + k*(z_w - z_b) + k_t*(z_w - r) = 0"
  order: 4
  classification: linear, time-invariant
  state:
    - "x1' = x2"
    - "x2' = (k*x1 - c*x2 - k*x3 + c*x4)/M"
    - "x3' = x4"
    - "x4' = (k*x1 + c*x2 - (k + k_t)*x3 - c*x4 + k_t*r)/m"
  A: "[[0, 1, 0, 0], [k/M, -c/M, -k/M, c/M], [0, 0, 0, 1], [k/m, c/m, -(k + k_t)/m, -c/m]]"
  B: "[[0], [0], [0], [k_t/m]]"
  C: "[[1, 0, 0, 0]]"
  D: "[[0]]"
p2:
  ode:
    - "C*v_C' = i_L"
    - "L*i_L' - R*i_L + v_C = v_s"
  order: 2
  classification: LTI
p4:
  ode: "A*h_T1' - h_T1/R = q_in"
  order: 1
  classification: LTI
  state: "x1' = x1/(A*R) + q_in/A"
  A: "[[1/(A*R)]]"
  B: "[[1/A]]"
  C: "[[1/R]]"
  D: "[[0]]"
