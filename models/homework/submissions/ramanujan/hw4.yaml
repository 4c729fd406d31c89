state: ["x1' = x2", "x2' = (u - b*x2 - k*x1)/m"]
A: [[0, 1], [-k/m, -b/m]]
B: [0, 1/m]
