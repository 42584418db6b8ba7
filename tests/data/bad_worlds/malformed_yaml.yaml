# expect-key: -
name: malformed
objects:
  - {kind: box, material: default, xyz: [0, 0, 0], size: [1, 1, 1]
  - {kind: box, material: default, xyz: [2, 0, 0], size: [1, 1, 1]}
