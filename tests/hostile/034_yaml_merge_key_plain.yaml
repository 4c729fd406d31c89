name: msd
parameters:
  m:
    <<: {description: mass, unit: kg}
