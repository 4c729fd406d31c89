classification: "linear, time-invariant"
