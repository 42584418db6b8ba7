# flat_box: the smallest useful world, a flat 40 x 40 m plane with one box standing on it.
name: flat_box
seed: 1
materials:
  - {name: grass, color: [0.36, 0.5, 0.28], texture: grass, texture_scale_m: 2.0, roughness: 0.95}
  - {name: crate, color: [0.66, 0.5, 0.32], texture: wood, texture_scale_m: 1.0}
terrain:
  material: grass
  flat: {size: [40, 40], cell_m: 1.0, height_m: 0.0}
objects:
  - {kind: box, name: box, material: crate, xyz: [5, 0, 0], on_ground: true, size: [2, 2, 1.5]}
