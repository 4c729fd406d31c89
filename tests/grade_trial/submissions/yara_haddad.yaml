student: Yara Haddad
id: yhaddad
p3:
  ode: "(J_m + J_L/N^2)*theta_m'' + B_m*theta_m' + K_L/N^2*theta_m = T"
p4:
  ode: "A*h_T1' + h_T1/R = q_in"
