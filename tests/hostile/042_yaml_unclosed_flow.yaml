name: msd
parameters: {m: {description: mass}
