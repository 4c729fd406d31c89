student: "abc\u202edcba"
ode: "m*q'' + b*q' + k*q = u + d"
order: 2
