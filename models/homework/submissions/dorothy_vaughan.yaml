# Homework 3 and 4 not handed in: every required item of them is missing (0 points).
student: Dorothy Vaughan
id: dorothy.vaughan@example.edu
hw1:
  ode: "J*theta'' = tau - b_theta*theta' - k_theta*theta"
  order: 2
  initial_conditions: "theta(0), theta'(0)"
  free_body: "tau counterclockwise; spring and damper clockwise for positive theta, theta'."
hw2:
  ode: "q'' + (b/m)*q' + (k/m)*q = (u + d)/m"
  output: "y = q'"
  dynamics: "No, only which signal we look at."
