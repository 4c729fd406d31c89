# Broken YAML (an unclosed list): the whole file cannot be read, so nothing is graded.
student: Kurt Goedel
hw1:
  ode: [J*theta'' + b_theta*theta' + k_theta*theta = tau
  order: 2
