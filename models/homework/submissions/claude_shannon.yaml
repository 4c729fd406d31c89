# Unreadable items: each is that item's error, the rest of the file is graded.
student: Claude Shannon
id: claude.shannon@example.edu
hw1:
  ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
  order: 2
  initial_conditions: "x(0), theta'(0)"
hw2:
  ode: "m*q'' + b*q' + k*q = u + d"
  output: "y = x_2"
  dynamics: "No"
hw3a: {classification: "linear, time-invariant"}
hw3b: {classification: "nonlinear, time-invariant"}
hw3c: {classification: "linear, time-varying"}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  state: ["x1' = x2", "x2' = (u - b*x2 - k*x1)/m +"]
