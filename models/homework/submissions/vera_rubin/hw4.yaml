state: ["x1' = x2"]
