"""Per-kind checkers: state equations, outputs, matrices, classification, instructor mistakes."""
