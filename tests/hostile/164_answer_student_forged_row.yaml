student: "me\r\nz.yaml   other  ok   ok     2/2"
ode: "m*q'' + b*q' + k*q = u + d"
order: 2
