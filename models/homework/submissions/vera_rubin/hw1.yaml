student: Vera Rubin
id: vera.rubin@example.edu
ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
order: 2
initial_conditions: "theta(0), theta'(0)"
free_body: "Spring and damper torques, and tau."
