# expect-key: objects[0].radius_m
# A subnormal radius (1e-320) is positive and finite, and absurd.
name: bad
materials:
  - {name: concrete}
objects:
  - {kind: cylinder, xyz: [3, 0, 0], radius_m: 1e-320, height_m: 1, material: concrete}
