student: Gus Lind
id: glind
p1:
  ode:
    - "M*z_b'' + c*(z_b' - z_w') + k*(z_b - z_w) = 0"
    - "m*z_w'' + k*(z_w - z_b) + k_t*(z_w - r) = 0"
  order: 4
  classification: linear, time-invariant
  state:
    - "x1' = x2"
    - "x2' = (-k*x1 - c*x2 + k*x3 + c*x4)/M"
    - "x3' = x4"
    - "x4' = (k*x1 + c*x2 - (k + k_t)*x3 - c*x4)/m"
  B: "[[0], [0], [0], [0]]"
p2:
  ode:
    - "C*v_C' = i_L"
    - "L*i_L' + v_C = v_s"
  state:
    - "x1' = x2/C"
    - "x2' = (v_s - x1)/L"
p3:
  ode: "(J_m + J_L/N^2)*theta_m'' + K_L/N^2*theta_m = T"
p4:
  ode: "A*h_T1' = q_in"
  order: 1
  classification: linear, time-invariant
