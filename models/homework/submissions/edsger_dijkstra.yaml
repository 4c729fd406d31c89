# Answers in LaTeX.
student: Edsger Dijkstra
id: edsger.dijkstra@example.edu
hw1:
  ode: 'J\ddot{\theta}(t) + b_\theta\dot{\theta}(t) + k_\theta\theta(t) = \tau(t)'
  order: 2
  initial_conditions: '\theta(0), \dot{\theta}(0)'
  free_body: 'Torques: $-k_\theta \theta$, $-b_\theta \dot\theta$ and $\tau$.'
hw2:
  ode: 'm\ddot{q} + b\dot{q} + kq = u + d'
  output: 'y = \dot{q}'
  dynamics: "The dynamics do not change."
hw3a: {classification: "linear, time-invariant"}
hw3b: {classification: "nonlinear, time-invariant"}
hw3c: {classification: "linear, time-varying"}
hw3d: {classification: "nonlinear, time-invariant"}
hw4:
  state: ['\dot{x}_1 = x_2', '\dot{x}_2 = \frac{u - b x_2 - k x_1}{m}']
