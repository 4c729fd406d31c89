"""Reading answers: options and answers files, the safe parse, the classification vocabulary, state choices."""
