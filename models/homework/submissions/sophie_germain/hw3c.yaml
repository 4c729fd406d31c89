classification: "linear, time-varying"
