latex: true
ode: '\input{/etc/passwd}'
