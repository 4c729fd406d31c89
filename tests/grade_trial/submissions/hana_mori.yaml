student: Hana Mori
id: hmori
p1:
  ode:
    - "M*z_b'' + c(t)*(z_b' - z_w') + k*(z_b - z_w) = 0"
    - "m*z_w'' + c(t)*(z_w' - z_b') + k*(z_w - z_b) + k_t*(z_w - r(t)) = 0"
  order: 4
  classification: linear, time-varying
p2:
  ode:
    - "C*v_C'(t) = i_L(t)"
    - "L*i_L'(t) + R(t)*i_L(t) + v_C(t) = v_s(t)"
  classification: nonlinear, time-invariant
p4:
  ode: "A*h_T1'(t) + h_T1(t)/R = q_in(t)"
  classification: "linear, time-invariant"
