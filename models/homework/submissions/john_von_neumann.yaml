# Classifications that leave out the time dependence, and a wrong pendulum classification.
student: John von Neumann
id: john.vonneumann@example.edu
hw1:
  ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
  order: 2
  initial_conditions: "theta(0), theta'(0)"
  free_body: "Spring and damper oppose the motion."
hw2:
  ode: "m*q'' + b*q' + k*q = u + d"
  output: "y = x2"
  dynamics: "No."
hw3a: {classification: linear}
hw3b: {classification: nonlinear}
hw3c: {classification: "linear, time-varying"}
hw3d: {classification: "linear, time-invariant"}
hw4:
  state: ["x1' = x2", "x2' = (u - b*x2 - k*x1)/m"]
