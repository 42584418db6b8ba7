# expect-key: objects[0].size
# A box 5 km long on a 20 m terrain: finite and within the size range, but the maps cover the world's bounds,
# so it is blamed here (its size) instead of later in the map builder.
name: bad
materials:
  - {name: concrete}
terrain:
  flat: {size: [20, 20]}
objects:
  - {kind: box, xyz: [3, 0, 0], size: [5000, 1, 1], material: concrete}
