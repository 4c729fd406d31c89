ode: "m*q'' + b*q' + k*q<<<1500* + q - q>>> = u + d"
