# Her own states (x1 = q', x2 = q): homework 4 fixes them, so the equations are wrong there.
student: Emmy Noether
id: emmy.noether@example.edu
hw1:
  ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
  order: 2
  initial_conditions: "theta(0), theta'(0)"
  free_body: "Three torques: tau, -k_theta theta, -b_theta theta'."
hw2:
  ode: "m*q'' + b*q' + k*q = u + d"
  output: "y = x2"
  dynamics: "No."
hw3a: {classification: "linear, time-invariant"}
hw3b: {classification: "nonlinear, time-invariant"}
hw3c: {classification: "linear, time-varying"}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  states: "x1 = q', x2 = q"
  state: ["x1' = (u - b*x1 - k*x2)/m", "x2' = x1"]
