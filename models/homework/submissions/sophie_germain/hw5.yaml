# Homework 5 is not in the assignment: the file is noted, not graded.
explanation: "I would neglect the air resistance at low speed."
