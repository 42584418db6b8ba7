# expect-key: objects[1].size
name: negative_size
objects:
  - {kind: box, material: default, xyz: [0, 0, 0], size: [1, 1, 1]}
  - {kind: building, material: default, xy: [5, 5], size: [4, -3, 6]}
