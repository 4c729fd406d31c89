student: Xan Bell
id: xbell
p1:
  classification: nonlinear, time-invariant
  order: 3
p2:
  classification: "linear, time-varying"
  order: "2.5"
p3:
  classification: banana
  order: -2
p4:
  classification: ""
  order: ""
