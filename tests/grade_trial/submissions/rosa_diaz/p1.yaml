student: Rosa Diaz
id: rdiaz
ode:
  - "M*z_b'' + c*(z_b' - z_w') + k*(z_b - z_w) = 0"
  - "m*z_w'' + c*(z_w' - z_b') + k*(z_w - z_b) + k_t*(z_w - r) = 0"
order: 4
classification: LTI
