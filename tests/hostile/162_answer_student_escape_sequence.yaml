student: "\e]0;pwned\a\e[2J"
ode: "m*q'' + b*q' + k*q = u + d"
order: 2
