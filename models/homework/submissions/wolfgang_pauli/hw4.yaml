state: ["x2' = -k/m*x1 - b/m*x2 + u/m", "x1' = x2"]
