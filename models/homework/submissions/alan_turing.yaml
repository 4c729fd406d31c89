# A sign error on the spring term (half the points), the rest right.
student: Alan Turing
id: alan.turing@example.edu
hw1:
  ode: "J*theta'' + b_theta*theta' - k_theta*theta = tau"
  order: 2
  initial_conditions: "theta(0), theta'(0)"
  free_body: "Spring and damper torques oppose theta; tau drives it."
hw2:
  ode: "m*q'' + b*q' + k*q = u + d"
  output: "y = q'"
  dynamics: "No."
hw3a: {classification: LTI}
hw3b: {classification: "nonlinear, time invariant"}
hw3c: {classification: LTV}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  state: ["x1' = x2", "x2' = -k/m*x1 - b/m*x2 + u/m"]
