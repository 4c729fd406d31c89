# Named hw3, not hw3a ... hw3d: noted, not graded.
classification: "linear, time-invariant"
