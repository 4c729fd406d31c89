name: first_order
parameters:
  T: {description: time constant}
inputs:
  u: {description: input}
coordinates:
  y: {description: output}
equations:
  - "T*y' + y = u; import os"
