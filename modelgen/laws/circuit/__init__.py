"""One graph machinery for circuits and coupled systems: graph, loop and node methods, order reduction."""
