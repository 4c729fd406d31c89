"""Analogous systems (Lecture 2 §9, Table 3): the same structure in another domain."""
