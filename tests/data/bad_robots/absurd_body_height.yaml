# A body 1e300 m high.
name: bad
body:
  mass_kg: 12
  size_m: [0.5, 0.5, 1e300]
