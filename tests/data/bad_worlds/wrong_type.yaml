# expect-key: objects[0].radius_m
name: wrong_type
objects:
  - kind: sphere
    material: default
    xyz: [0, 0, 1]
    radius_m: [1, 2]
