# A key the assignment does not ask for (an item's error), and "first" order.
student: Katherine Johnson
id: katherine.johnson@example.edu
hw1:
  ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
  order: first
  initial_conditions: "theta(0)"
  explanation: "I summed the torques about the axis."
  free_body: "Applied torque tau, spring torque, damper torque."
hw2:
  ode: "m*q'' + b*q' + k*q = u + d"
  output: "y = x2"
  dynamics: "No."
hw3a: {classification: "linear, time-invariant"}
hw3b: {classification: "nonlinear, time-invariant"}
hw3c: {classification: "linear, time-varying"}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  state: ["x1' = x2", "x2' = (u - b*x2 - k*x1)/m"]
