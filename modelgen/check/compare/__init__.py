"""Comparing an answer with the model: the reference, equality up to factor, numeric cross-check, feedback."""
