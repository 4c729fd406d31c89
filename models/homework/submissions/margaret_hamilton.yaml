# A sign error in a state equation (half its share), and the extra-credit matrices.
student: Margaret Hamilton
id: margaret.hamilton@example.edu
hw1:
  ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
  order: 2
  initial_conditions: "theta(0), theta'(0)"
  free_body: "tau counterclockwise, spring and damper against the motion."
hw2:
  ode: "m*q'' + b*q' + k*q = u + d"
  output: "y = x2"
  dynamics: "No: the same differential equation, only h changes."
hw3a: {classification: "linear, time-invariant"}
hw3b: {classification: "nonlinear, time-invariant"}
hw3c: {classification: "linear, time-varying"}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  state: ["x1' = x2", "x2' = (u - b*x2 + k*x1)/m"]
  A: [[0, 1], [-k/m, -b/m]]
  B: [[0], [1/m]]
