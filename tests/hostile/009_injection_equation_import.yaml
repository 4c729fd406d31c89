name: first_order
parameters:
  T: {description: time constant}
  K: {description: gain}
inputs:
  u: {description: input}
coordinates:
  y: {description: output}
equations:
  - "T*y' + y = K*u"
  - "__import__('subprocess').run('id') = 0"
