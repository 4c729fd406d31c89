# Lecture 2 (ME 41100), homework 1-4: the problems, the items each asks for and their points.
# `modelgen grade models/homework/assignment.yaml models/homework/submissions` grades a class.
title: Lecture 2 homework
# The share of an item's points a fault keeps, for every item (an item may give its own).
partial_credit:
  sign_error: 0.5
problems:
  hw1:
    title: "Homework 1: inertia, torsional spring and rotational damper"
    spec: rotational
    items:
      ode: {points: 4, partial_credit: {missing_term: 0.25}}
      order: 1
      initial_conditions: 1
      free_body:
        title: free-body diagram
        text: "Draw the free-body diagram: which torques act on the inertia, and in which sense?"
        points: 2
  hw2:
    title: "Homework 2: velocity measured instead of position"
    spec: msd_velocity_output
    items:
      ode: 3
      output: 2
      dynamics:
        title: output and dynamics
        text: "Does changing the measured output change the plant dynamics?"
        points: 1
  hw3a:
    title: "Homework 3(a): m x'' + b x' + k x = u"
    spec: hw3_a
    items: {classification: 1}
  hw3b:
    title: "Homework 3(b): m x'' + b x' + k x^3 = u"
    spec: hw3_b
    items: {classification: 1}
  hw3c:
    title: "Homework 3(c): m x'' + b(t) x' + k x = u"
    spec: hw3_c
    items: {classification: 1}
  hw3d:
    title: "Homework 3(d): J theta'' + b_theta theta' + m g l sin(theta) = tau"
    spec: hw3_d
    items: {classification: 1}
  hw4:
    title: "Homework 4: two first-order equations with x1 = q, x2 = q'"
    spec: hw4_state_form
    fixed_states: true
    items:
      state: {points: 4, partial_credit: {wrong_coefficient: 0.5}}
      A: {points: 1, required: false}   # extra credit
      B: {points: 1, required: false}   # extra credit
