student: Vic Tran
id: vtran
p3:
  ode: "(N^2*J_m + J_L)*theta_L'' + N^2*B_m*theta_L' + K_L*theta_L = N*T"
  order: 2
  classification: LTI
