classification: "nonlinear, time-invariant"
