# Sizes must be positive.
name: bad
body:
  mass_kg: 12
  size_m: [0.5, -0.5, 0.3]
