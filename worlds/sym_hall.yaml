# sym_hall: an 18 x 6 m hall (interior x 0..18, y 0..6) split into three rooms by two partitions (x = 5 and
# x = 13), each with a 1.4 m doorway at y = 3, laid out 180-degree symmetric about the centre (9, 3): every
# object at (x, y) has a twin at (18 - x, 6 - y), so a pose and its half-turn about the centre see the same
# scans. One crate in the north-east corner of the east room has no twin: it breaks the symmetry, but only the
# laser of a robot near the east doorway (x > ~11 on the centre line) can see it through the door. The path
# hall_east drives the centre line eastwards from x = 10 (east of the centre, so a pose and its twin never
# coincide in x-y on the route) through that doorway and turns north towards the crate. For the health test of a global start
# (scenarios/health_sym_hall_global.yaml): `uncertain` until the crate comes into view.
name: sym_hall
seed: 7
materials:
  - {name: floor, color: [0.5, 0.5, 0.52], roughness: 1.0}
  - {name: wall, color: [0.88, 0.86, 0.8]}
  - {name: crate, color: [0.66, 0.5, 0.32], texture: wood, texture_scale_m: 1.0}
  - {name: steel, color: [0.55, 0.57, 0.6], roughness: 0.35}
terrain:
  material: floor
  flat: {size: [20, 8], origin: [-1.0, -1.0], cell_m: 0.5}
paths:
  - {name: hall_east, material: floor, width_m: 0.8, closed: false, points: [[10.0, 3.0], [15.0, 3.0], [15.0, 5.0]]}
objects:
  # Outer walls: centre lines 0.1 m outside the interior.
  - {kind: wall, name: wall_south, material: wall, from: [-0.2, -0.1], to: [18.2, -0.1], height_m: 2.5, thickness_m: 0.2}
  - {kind: wall, name: wall_north, material: wall, from: [-0.2, 6.1], to: [18.2, 6.1], height_m: 2.5, thickness_m: 0.2}
  - {kind: wall, name: wall_west, material: wall, from: [-0.1, -0.1], to: [-0.1, 6.1], height_m: 2.5, thickness_m: 0.2}
  - {kind: wall, name: wall_east, material: wall, from: [18.1, -0.1], to: [18.1, 6.1], height_m: 2.5, thickness_m: 0.2}
  # The two partitions, each other's twin, doorways at y = 3 (lintels at 2.1 m).
  - {kind: wall, name: partition_west, material: wall, from: [5.0, 0.0], to: [5.0, 6.0], height_m: 2.5, thickness_m: 0.2,
     doors: [{at_m: 3.0, width_m: 1.4, height_m: 2.1}]}
  - {kind: wall, name: partition_east, material: wall, from: [13.0, 0.0], to: [13.0, 6.0], height_m: 2.5, thickness_m: 0.2,
     doors: [{at_m: 3.0, width_m: 1.4, height_m: 2.1}]}
  # Middle room: three pairs of twins, none of them mirrored about x = 9 or y = 3 (so the half-turn is the only
  # symmetry).
  - {kind: box, name: crate_a, material: crate, xy: [7.0, 1.0], size: [0.6, 0.6, 1.0], on_ground: true}
  - {kind: box, name: crate_a_twin, material: crate, xy: [11.0, 5.0], size: [0.6, 0.6, 1.0], on_ground: true}
  - {kind: cylinder, name: pillar_b, material: steel, xy: [6.2, 4.5], radius_m: 0.25, height_m: 2.0, on_ground: true}
  - {kind: cylinder, name: pillar_b_twin, material: steel, xy: [11.8, 1.5], radius_m: 0.25, height_m: 2.0, on_ground: true}
  - {kind: box, name: crate_c, material: crate, xy: [8.6, 4.6], size: [0.8, 0.4, 1.2], on_ground: true}
  - {kind: box, name: crate_c_twin, material: crate, xy: [9.4, 1.4], size: [0.8, 0.4, 1.2], on_ground: true}
  # West and east rooms: twins of each other.
  - {kind: box, name: crate_d, material: crate, xy: [2.5, 5.0], size: [1.2, 0.6, 1.2], on_ground: true}
  - {kind: box, name: crate_d_twin, material: crate, xy: [15.5, 1.0], size: [1.2, 0.6, 1.2], on_ground: true}
  - {kind: cylinder, name: pillar_e, material: steel, xy: [1.0, 2.0], radius_m: 0.3, height_m: 2.0, on_ground: true}
  - {kind: cylinder, name: pillar_e_twin, material: steel, xy: [17.0, 4.0], radius_m: 0.3, height_m: 2.0, on_ground: true}
  # The one object without a twin (its twin's place, (1.1, 0.7) in the west room, is empty).
  - {kind: box, name: odd_crate, material: crate, xy: [16.9, 5.3], size: [1.4, 1.0, 1.2], on_ground: true}
