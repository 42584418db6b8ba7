# overhang: a flat roof on four posts over flat ground; the ground under the roof is drivable, so an
# elevation map (highest surface) and a multi-level map (road and roof) disagree there.
name: overhang
seed: 2
materials:
  - {name: ground, color: [0.5, 0.5, 0.48], texture: concrete, texture_scale_m: 3.0}
  - {name: roof, color: [0.55, 0.3, 0.25], texture: tile, texture_scale_m: 1.0}
  - {name: steel, color: [0.6, 0.62, 0.65], texture: metal, roughness: 0.4}
terrain:
  material: ground
  flat: {size: [40, 40], cell_m: 1.0}
objects:
  - {kind: box, name: roof, material: roof, xyz: [6, 0, 2.6], size: [6, 4, 0.2]}
  - {kind: cylinder, name: post_ne, material: steel, xyz: [8.8, 1.8, 0], on_ground: true, radius_m: 0.1, height_m: 2.5}
  - {kind: cylinder, name: post_nw, material: steel, xyz: [3.2, 1.8, 0], on_ground: true, radius_m: 0.1, height_m: 2.5}
  - {kind: cylinder, name: post_se, material: steel, xyz: [8.8, -1.8, 0], on_ground: true, radius_m: 0.1, height_m: 2.5}
  - {kind: cylinder, name: post_sw, material: steel, xyz: [3.2, -1.8, 0], on_ground: true, radius_m: 0.1, height_m: 2.5}
