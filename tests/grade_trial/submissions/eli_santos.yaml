student: Eli Santos
id: esantos
p1:
  ode:
    - "M*z_b'' + c*z_b' - c*z_w' + k*z_b - k*z_w = 0"
    - "m*z_w'' + c*z_w' - c*z_b' + (k + k_t)*z_w - k*z_b = k_t*r"
  order: 4
  classification: linear, time-invariant
  states: "x1 = z_b, x2 = z_w, x3 = z_b', x4 = z_w'"
  state:
    - "x1' = x3"
    - "x2' = x4"
    - "x3' = (-k*x1 + k*x2 - c*x3 + c*x4)/M"
    - "x4' = (k*x1 - (k + k_t)*x2 + c*x3 - c*x4 + k_t*r)/m"
  A: "[[0, 0, 1, 0], [0, 0, 0, 1], [-k/M, k/M, -c/M, c/M], [k/m, -(k + k_t)/m, c/m, -c/m]]"
  B: "[[0], [0], [0], [k_t/m]]"
  C: "[[1, 0, 0, 0]]"
  D: "[[0]]"
p2:
  ode:
    - "C*v_C' = i_L"
    - "L*i_L' + R*i_L + v_C = v_s"
  order: 2
  classification: LTI
  states: "x1 = i_L, x2 = v_C"
  state:
    - "x1' = (v_s - R*x1 - x2)/L"
    - "x2' = x1/C"
  A: "[[-R/L, -1/L], [1/C, 0]]"
  B: "[[1/L], [0]]"
  C: "[[0, 1]]"
  D: "[[0]]"
p3:
  ode: "(N^2*J_m + J_L)*theta_m'' + N^2*B_m*theta_m' + K_L*theta_m = N^2*T"
  order: 2
  classification: LTI
  states: "x1 = theta_L, x2 = theta_L'"
  state:
    - "x1' = x2"
    - "x2' = (N*T - N^2*B_m*x2 - K_L*x1)/(N^2*J_m + J_L)"
  A: "[[0, 1], [-K_L/(N^2*J_m + J_L), -N^2*B_m/(N^2*J_m + J_L)]]"
  B: "[[0], [N/(N^2*J_m + J_L)]]"
  C: "[[1, 0]]"
  D: "[[0]]"
p4:
  ode: "A*h_T1' + h_T1/R = q_in"
  order: 1
  classification: LTI
  states: "x1 = A*h_T1"
  state: "x1' = q_in - x1/(A*R)"
  A: "[[-1/(A*R)]]"
  B: "[[1]]"
  C: "[[1/(A*R)]]"
  D: "[[0]]"
