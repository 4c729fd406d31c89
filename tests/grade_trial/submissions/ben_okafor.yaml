student: Ben Okafor
id: bokafor
p1:
  ode:
    - "-M*z_b'' = c*z_b' - c*z_w' + k*z_b - k*z_w"
    - "2*m*z_w'' + 2*c*z_w' - 2*c*z_b' + 2*(k + k_t)*z_w - 2*k*z_b - 2*k_t*r = 0"
  order: "4"
  classification: "LTI"
  state:
    - "x3' = x4"
    - "x1' = x2"
    - "x4' = k/m*x1 + c/m*x2 - (k + k_t)/m*x3 - c/m*x4 + k_t/m*r"
    - "x2' = -k/M*x1 - c/M*x2 + k/M*x3 + c/M*x4"
  A: "[0 1 0 0; -k/M -c/M k/M c/M; 0 0 0 1; k/m c/m -(k+k_t)/m -c/m]"
  B: "[0; 0; 0; k_t/m]"
  C: "[1 0 0 0]"
  D: "0"
p2:
  ode:
    - "L*C*i_L' + R*C*i_L + C*v_C - C*v_s = 0"
    - "v_C' - i_L/C = 0"
  order: second
  classification: "linear and time invariant"
  state:
    - "x2' = -(1/L)*x1 - (R/L)*x2 + (1/L)*v_s"
    - "x1' = (1/C)*x2"
  A: "[0 1/C; -1/L -R/L]"
  B: "[0; 1/L]"
  C: "[1 0]"
  D: "[0]"
p3:
  ode: "(N^2*J_m + J_L)*theta_m'' + N^2*B_m*theta_m' + K_L*theta_m = N^2*T"
  order: 2
  classification: LTI
  state:
    - "x2' = -K_L/(N^2*J_m + J_L)*x1 - N^2*B_m/(N^2*J_m + J_L)*x2 + N^2/(N^2*J_m + J_L)*T"
    - "x1' = x2"
  A: "[0 1; -K_L/(J_L + N^2*J_m) -B_m*N^2/(J_L + N^2*J_m)]"
  B: "[0; N^2/(J_L + N^2*J_m)]"
  C: "[1/N 0]"
  D: "0"
p4:
  ode: "A*R*h_T1' + h_T1 = R*q_in"
  order: 1
  classification: LTI
  state: "x1' = (R*q_in - x1)/(A*R)"
  A: "-1/(A*R)"
  B: "1/A"
  C: "1/R"
  D: "0"
