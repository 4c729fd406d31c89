student: Lea Roux
id: lroux
p1:
  ode:
    - "M*z_B'' + c*(z_b' - z_w') + k*(z_b - z_w) = 0"
    - "m*z_w'' + c*(z_w' - z_b') + k*(z_w - z_b) + kt*(z_w - r) = 0"
  order: 4
  classification: linear, time-invariant
p2:
  ode:
    - "C*v_C' = i_L"
    - "L*i_L' + R*i_L + v_C = v_s)"
  order: 2
  state:
    - "x1' = x2/C"
    - "x2' = (v_s - x1 - R*x2)/L"
  A: "[[0, 1/C], [-1/L, -R/L]"
p3:
  ode: "(J_m + J_L/N**2)*theta_m'' + B_m*theta_m' + K_L/N^2*theta_m = T"
  order: 2
p4:
  ode: "A*h' + h/R = q_in"
  order: 1
