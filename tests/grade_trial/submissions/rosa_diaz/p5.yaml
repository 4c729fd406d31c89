ode: "x' = u"
