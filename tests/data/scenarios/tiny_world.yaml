# A tiny flat world for the runner's tests: 40 x 40 m of flat ground, one box, a wall and a square path.
name: tiny_world
materials:
  - {name: concrete, color: [0.6, 0.6, 0.6]}
terrain:
  flat: {size: [40, 40], cell_m: 1.0, height_m: 0.0}
paths:
  - {name: square, points: [[0, 0], [6, 0], [6, 6], [0, 6]], closed: true, width_m: 2.0}
objects:
  - {kind: box, name: block, xyz: [3, -4, 0], size: [1, 1, 1], material: concrete, on_ground: true}
  - {kind: box, name: wall, xyz: [12, 0, 0], size: [0.5, 20, 2], material: concrete, on_ground: true}
