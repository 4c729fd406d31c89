student: Ada Lovelace
id: ada.lovelace@example.edu
hw1:
  ode: "J*theta'' + b_theta*theta' + k_theta*theta = tau"
  order: 2
  initial_conditions: "theta(0), theta'(0)"
  free_body: >
    The spring torque -k_theta*theta and the damper torque -b_theta*theta' oppose the
    motion; the applied torque tau acts counterclockwise.
hw2:
  ode: "m*q'' + b*q' + k*q = u + d"
  output: "y = x2"
  dynamics: "No: the output equation changes, the dynamics (and the characteristic polynomial) do not."
hw3a: {classification: "linear, time-invariant"}
hw3b: {classification: "nonlinear, time-invariant"}
hw3c: {classification: "linear, time-varying"}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  state:
    - "x1' = x2"
    - "x2' = (u - b*x2 - k*x1)/m"
  A: [[0, 1], [-k/m, -b/m]]
  B: [0, 1/m]
