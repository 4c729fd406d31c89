# Position measured instead of velocity in homework 2.
student: Hedy Lamarr
id: hedy.lamarr@example.edu
hw1:
  ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
  order: 2
  initial_conditions: "theta(0), theta'(0)"
  free_body: "tau, spring and damper torques."
hw2:
  ode: "m*q'' + b*q' + k*q = u + d"
  output: "y = x1"
  dynamics: "Yes, the output changes the model."
hw3a: {classification: "linear, time-invariant"}
hw3b: {classification: "nonlinear, time-invariant"}
hw3c: {classification: "linear, time-varying"}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  state: ["x1' = x2", "x2' = (u - b*x2 - k*x1)/m"]
