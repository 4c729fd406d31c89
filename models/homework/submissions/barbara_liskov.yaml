# The damping term forgotten in homework 1; 3(c) called time-invariant.
student: Barbara Liskov
id: barbara.liskov@example.edu
hw1:
  ode: "J*theta'' + k_theta*theta = tau"
  order: second
  initial_conditions: "theta(0), theta'(0)"
  free_body: "Only the spring torque and the applied torque."
hw2:
  ode: "m*q'' + b*q' + k*q = u + d"
  output: "y = x2"
  dynamics: "No, the plant is the same."
hw3a: {classification: "linear, time-invariant"}
hw3b: {classification: "nonlinear, time-invariant"}
hw3c: {classification: "linear, time-invariant"}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  state: ["x1' = x2", "x2' = (u - b*x2 - k*x1)/m"]
