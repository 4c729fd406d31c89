state: ["x1' = x2", "x2' = (u - b*x2 - k*x1)/m"]
