student: Wolfgang Pauli
id: wolfgang.pauli@example.edu
ode: "J*theta'' + 2*b_theta*theta' + k_theta*theta = tau"
order: 2
initial_conditions: "theta(0), theta'(0)"
free_body: "tau, spring, damper."
