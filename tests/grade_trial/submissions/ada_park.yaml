student: Ada Park
id: apark
p1:
  ode:
    - "M*z_b'' + c*(z_b' - z_w') + k*(z_b - z_w) = 0"
    - "m*z_w'' + c*(z_w' - z_b') + k*(z_w - z_b) + k_t*(z_w - r) = 0"
  order: 4
  classification: linear, time-invariant
  state:
    - "x1' = x2"
    - "x2' = (-k*x1 - c*x2 + k*x3 + c*x4)/M"
    - "x3' = x4"
    - "x4' = (k*x1 + c*x2 - (k + k_t)*x3 - c*x4 + k_t*r)/m"
  A: "[[0, 1, 0, 0], [-k/M, -c/M, k/M, c/M], [0, 0, 0, 1], [k/m, c/m, -(k + k_t)/m, -c/m]]"
  B: "[[0], [0], [0], [k_t/m]]"
  C: "[[1, 0, 0, 0]]"
  D: "[[0]]"
p2:
  ode:
    - "C*v_C' = i_L"
    - "L*i_L' + R*i_L + v_C = v_s"
  order: 2
  classification: LTI
  state:
    - "x1' = x2/C"
    - "x2' = (v_s - x1 - R*x2)/L"
  A: "[[0, 1/C], [-1/L, -R/L]]"
  B: "[[0], [1/L]]"
  C: "[[1, 0]]"
  D: "[[0]]"
p3:
  ode: "(J_m + J_L/N^2)*theta_m'' + B_m*theta_m' + K_L/N^2*theta_m = T"
  order: 2
  classification: linear, time-invariant
  state:
    - "x1' = x2"
    - "x2' = (T - B_m*x2 - K_L/N^2*x1)/(J_m + J_L/N^2)"
  A: "[[0, 1], [-K_L/(N^2*J_m + J_L), -N^2*B_m/(N^2*J_m + J_L)]]"
  B: "[[0], [N^2/(N^2*J_m + J_L)]]"
  C: "[[1/N, 0]]"
  D: "[[0]]"
p4:
  ode: "A*h_T1' + h_T1/R = q_in"
  order: 1
  classification: linear, time-invariant
  state: "x1' = -x1/(A*R) + q_in/A"
  A: "[[-1/(A*R)]]"
  B: "[[1/A]]"
  C: "[[1/R]]"
  D: "[[0]]"
