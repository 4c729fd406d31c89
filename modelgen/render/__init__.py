"""Renderers: one module per output format (text, LaTeX, JSON), sections and tables as plain data."""
