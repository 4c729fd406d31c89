# A folder with only two of the problems: the others are missing.
student: Rosalind Franklin
id: rosalind.franklin@example.edu
ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
order: 2
initial_conditions: "theta(0), theta'(0)"
free_body: "Spring torque and damper torque against tau."
