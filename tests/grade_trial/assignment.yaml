# A first system-dynamics course's homework on four systems that are not bundled models
# (the specs beside this file), graded as an instructor would: tests/test_grade_trial.py grades
# the class in submissions/ (plus files that cannot be read, written by the test) and checks
# every gradebook row.
title: Homework 5
partial_credit:
  sign_error: 0.5
  missing_term: 0.25
  wrong_coefficient: 0.5
  time_dependence: 0.5
problems:
  p1:
    title: "Problem 1: quarter-car on a road profile"
    spec: quarter_car_road.yaml
    items:
      ode: 4
      order: 1
      classification: 1
      state: 4
      A: 2
      B: 1
      C: 1
      D: 1
  p2:
    title: "Problem 2: series RLC circuit, capacitor voltage out"
    spec: rlc_vc.yaml
    items:
      ode: 2
      order: 1
      classification: 1
      state: 2
      A: {points: 1, partial_credit: {swapped: 0.5}}
      B: 1
      C: 1
      D: 1
  p3:
    title: "Problem 3: geared motor shaft"
    spec: geared_shaft.yaml
    fixed_states: true
    partial_credit: {different_states: 0.5}
    items:
      ode: 3
      order: 1
      classification: 1
      state: 2
      A: 2
      B: 1
      C: 1
      D: 1
  p4:
    title: "Problem 4: tank with a laminar outlet"
    spec: tank_laminar.yaml
    items:
      ode: 2
      order: 1
      classification: 1
      state: 1
      A: 1
      B: 1
      C: 1
      D: 1
