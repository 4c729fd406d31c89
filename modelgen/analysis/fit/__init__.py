"""Grey-box parameter estimation: fit a model's parameters to a measured response (CSV), with
standard errors, confidence intervals, identifiability and a validation on held-out data."""
