# No student: key: the file's name names the student.
hw1:
  ode: "J*theta'' + b_theta*theta' + k_theta*theta = u"
  order: 2
  initial_conditions: "theta(0), theta'(0)"
hw2:
  ode: "m*q'' + b*q' + k*q = u"
  output: "y = x2"
hw3a: {classification: "linear, time-invariant"}
hw3b: {classification: "linear, time-invariant"}
hw3c: {classification: "linear, time-varying"}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  state: ["x1' = x2", "x2' = (u - b*x2 - k*x1)/m"]
