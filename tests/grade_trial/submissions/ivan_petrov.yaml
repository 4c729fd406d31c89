student: Ivan Petrov
id: ipetrov
p1: {order: 2, classification: "linear, time-invariant"}
p2: {order: 1, classification: "linear, time-invariant"}
p3: {order: 2, classification: "linear, time-invariant"}
p4: {order: 0, classification: "linear, time-invariant"}
