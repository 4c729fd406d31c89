name: empty
coordinates:
  q: {description: position}
