# ramp: flat ground, a 10 deg ramp up onto a platform, and a wall further on to drive into.
name: ramp
seed: 4
materials:
  - {name: ground, color: [0.5, 0.5, 0.48], texture: concrete, texture_scale_m: 3.0}
  - {name: wood, color: [0.6, 0.45, 0.3], texture: wood, texture_scale_m: 1.0}
  - {name: brick, color: [0.6, 0.3, 0.22], texture: brick, texture_scale_m: 1.5}
terrain:
  material: ground
  flat: {size: [40, 30], origin: [-10, -15], cell_m: 1.0}
objects:
  # Foot at x = 2, rises along +x by 6 tan(10 deg) = 1.06 m to x = 8, then a 4 m platform to x = 12.
  - {kind: ramp, name: ramp, material: wood, xy: [2, 0], length_m: 6, width_m: 3, angle_deg: 10, thickness_m: 0.3,
     platform_length_m: 4}
  - {kind: wall, name: wall, material: brick, from: [20, -5], to: [20, 5], height_m: 1.5, thickness_m: 0.3}
