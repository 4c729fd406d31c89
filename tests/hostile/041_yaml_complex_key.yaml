name: msd
? [a, b]
: 1
