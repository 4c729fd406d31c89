classification: "nonlinear, time-varying"
