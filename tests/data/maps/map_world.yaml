# The world of the seed maps in this folder (README.md): 8 x 6 m of flat ground, a box, and a slab on four legs,
# so the MLS map has cells with two levels.
name: map_world
materials:
  - {name: concrete}
terrain:
  flat: {size: [8, 6], cell_m: 1.0}
objects:
  - {kind: box, xyz: [-2, 1, 0], size: [1, 1, 0.8], material: concrete, on_ground: true}
  - {kind: box, xyz: [1.5, -0.5, 1.2], size: [2, 2, 0.2], material: concrete}
