"""Check students' answers (ODEs, state form, matrices, classification) against a model."""
