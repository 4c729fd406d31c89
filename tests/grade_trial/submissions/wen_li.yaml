student: Wen Li
id: wli
p1:
  order: "4th"
  classification: "The system is linear and time invariant."
  C: "[1 0 0 0]"
  D: "0"
p2:
  order: "2nd order"
  classification: "LTI, second order"
p3:
  classification: "linear, constant coefficients"
p4:
  classification: "first-order LTI"
  order: first
