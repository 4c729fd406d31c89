name: msd
base: &base {description: mass}
parameters:
  m:
    <<: *base
