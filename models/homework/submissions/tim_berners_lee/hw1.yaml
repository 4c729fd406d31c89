student: Tim Berners-Lee
id: tim.bernerslee@example.edu
ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
order: 2
initial_conditions: "theta(0), theta'(0)"
free_body: "Sum of torques about the axis."
