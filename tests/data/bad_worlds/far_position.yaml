# expect-key: objects[0].xyz
# An object 1e8 m from the origin.
name: bad
materials:
  - {name: concrete}
objects:
  - {kind: box, xyz: [1e8, 0, 0], size: [1, 1, 1], material: concrete}
