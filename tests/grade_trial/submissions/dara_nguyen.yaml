student: Dara Nguyen
id: dnguyen
p1:
  ode:
    - '\frac{d^2 z_b}{dt^2} = -\frac{c}{M}\left(\frac{dz_b}{dt} - \frac{dz_w}{dt}\right) - \frac{k}{M}(z_b - z_w)'
    - '\frac{d^2 z_w}{dt^2} = \frac{1}{m}\left(c\left(\frac{dz_b}{dt} - \frac{dz_w}{dt}\right) + k(z_b - z_w) - k_t(z_w - r)\right)'
  order: four
  classification: linear time-invariant
  state:
    - "dx1/dt = x2"
    - "dx2/dt = (-k*x1 - c*x2 + k*x3 + c*x4)/M"
    - "dx3/dt = x4"
    - "dx4/dt = (k*x1 + c*x2 - (k + k_t)*x3 - c*x4 + k_t*r)/m"
  A: "[[0, 1, 0, 0], [-k/M, -c/M, k/M, c/M], [0, 0, 0, 1], [k/m, c/m, -(k + k_t)/m, -c/m]]"
  B: "[0, 0, 0, k_t/m]"
  C: "[1, 0, 0, 0]"
  D: "[0]"
p2:
  ode:
    - "C*dv_C/dt = i_L"
    - "L*di_L/dt = v_s - R*i_L - v_C"
  order: 2
  classification: linear, time invariant
  state:
    - "dx1/dt = x2/C"
    - "dx2/dt = (v_s - x1 - R*x2)/L"
  A: "[[0, 1/C], [-1/L, -R/L]]"
  B: "[0, 1/L]"
  C: "[1, 0]"
  D: "0"
p3:
  ode: '\left(J_m + \frac{J_L}{N^2}\right)\frac{d^2\theta_m}{dt^2} + B_m\frac{d\theta_m}{dt} + \frac{K_L}{N^2}\theta_m = T'
  order: 2
  classification: linear, time-invariant
  state:
    - "dx1/dt = x2"
    - "dx2/dt = (T - B_m*x2 - K_L*x1/N^2)/(J_m + J_L/N^2)"
  A: "[[0, 1], [-K_L/(N^2*J_m + J_L), -N^2*B_m/(N^2*J_m + J_L)]]"
  B: "[0, N^2/(N^2*J_m + J_L)]"
  C: "[1/N, 0]"
  D: "0"
p4:
  ode: "A*dh_T1/dt = q_in - h_T1/R"
  order: 1
  classification: linear, time-invariant
  state: "dx1/dt = q_in/A - x1/(A*R)"
  A: "-1/(A*R)"
  B: "1/A"
  C: "1/R"
  D: "0"
