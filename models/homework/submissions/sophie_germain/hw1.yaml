student: Sophie Germain
id: sophie.germain@example.edu
latex: true
ode: 'J\ddot\theta + b_\theta\dot\theta + k_\theta\theta = \tau'
order: '2'
initial_conditions: '\theta(0), \dot\theta(0)'
free_body: "The torsional spring and the damper resist; tau drives."
