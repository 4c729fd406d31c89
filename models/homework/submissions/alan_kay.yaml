# Homework 4 with a wrong coefficient (the assignment gives half for it), a wrong order.
student: Alan Kay
id: alan.kay@example.edu
hw1:
  ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
  order: 3
  initial_conditions: "theta(0), theta'(0)"
  free_body: "Three torques."
hw2:
  ode: "m*q'' + b*q' + k*q = u + d"
  output: "y = x2"
  dynamics: "No."
hw3a: {classification: "linear, time-invariant"}
hw3b: {classification: "nonlinear, time-invariant"}
hw3c: {classification: "linear, time-varying"}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  state: ["x1' = x2", "x2' = (u - b*x2 - 2*k*x1)/m"]
