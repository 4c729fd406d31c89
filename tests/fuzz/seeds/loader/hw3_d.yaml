# Homework 3(d): classify J θ'' + b_θ θ' + m g l sin θ = τ.
name: hw3_d
description: "Homework 3(d): J theta'' + b_theta theta' + m g l sin(theta) = tau"
domain: rotational
parameters: {J: inertia, b_theta: rotational damping, m: mass, g: gravitational acceleration, l: length}
inputs: {tau: applied torque}
coordinates: {theta: {description: angle}}
equations: ["J*theta'' + b_theta*theta' + m*g*l*sin(theta) = tau"]
outputs: {y: theta}
