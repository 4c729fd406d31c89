"""Numerical response of a model (optional extra modelgen[sim]) and the input signals it takes."""
