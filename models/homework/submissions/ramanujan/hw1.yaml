student: Srinivasa Ramanujan
id: s.ramanujan@example.edu
ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
order: 2
initial_conditions: "theta(0), theta'(0)"
free_body: "The applied torque against the spring and damper torques."
