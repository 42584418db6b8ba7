# office_cluttered: the office (worlds/office.yaml, copied: keep the two in step) in bad light and with
# occluders that are not in the image database: people-sized cylinders and carton stacks (see the end). Used by
# scenarios/office_image_query.yaml; every occluder is >= 0.8 m (plus half the robot) from office_query.
name: office_cluttered
seed: 5
lighting:  # bad light: low orange evening sun (long shadows through the room), half the ambient light
  sun_direction: [-0.8, -0.4, -0.45]
  sun_color: [0.9, 0.6, 0.35]
  ambient: [0.27, 0.25, 0.24]
  sky_zenith: [0.08, 0.1, 0.22]
  sky_horizon: [0.55, 0.35, 0.25]
materials:
  - {name: carpet, color: [0.35, 0.38, 0.45], texture: carpet, texture_scale_m: 0.5, roughness: 1.0}
  - {name: wall, color: [0.88, 0.86, 0.8], texture: painted_wall, texture_scale_m: 2.0}
  - {name: wood, color: [0.62, 0.46, 0.3], texture: wood, texture_scale_m: 0.8, roughness: 0.6}
  - {name: steel, color: [0.55, 0.57, 0.6], texture: metal, roughness: 0.35}
  - {name: poster_sunset, color: [0.8, 0.5, 0.3], texture: poster, texture_seed: 11, roughness: 0.5}
  - {name: clothes, color: [0.2, 0.22, 0.3], roughness: 0.9}
  - {name: cardboard, color: [0.6, 0.45, 0.28], roughness: 0.9}
  - {name: poster_map, color: [0.5, 0.6, 0.7], texture: poster, texture_seed: 23, roughness: 0.5}
terrain:
  material: carpet
  flat: {size: [17, 11.5], origin: [-0.85, -1.0], cell_m: 0.5}
paths:
  - {name: office_tour, material: carpet, width_m: 0.8, closed: true,
     points: [[2.5, 2.0], [12.5, 2.0], [12.5, 7.5], [2.5, 7.5]]}
  # A second, open route for image queries: the other way round (clockwise), on other columns (x = 2.2 and
  # 12.9 instead of 2.5 and 12.5), then back through the south doorway and up the aisle at x = 8.5 between the
  # desk block and the partition, which the tour never drives. Same doorway rows (the only ones with room).
  - {name: office_query, material: carpet, width_m: 0.8, closed: false,
     points: [[2.2, 2.0], [2.2, 7.5], [12.9, 7.5], [12.9, 2.0], [8.5, 2.0], [8.5, 6.0]]}
objects:
  # Outer walls: centre lines 0.1 m outside the interior so the room is exactly 15.3 x 9.5 m.
  - {kind: wall, name: wall_south, material: wall, from: [-0.2, -0.1], to: [15.5, -0.1], height_m: 2.8, thickness_m: 0.2}
  - {kind: wall, name: wall_north, material: wall, from: [-0.2, 9.6], to: [15.5, 9.6], height_m: 2.8, thickness_m: 0.2}
  - {kind: wall, name: wall_west, material: wall, from: [-0.1, -0.1], to: [-0.1, 9.6], height_m: 2.8, thickness_m: 0.2}
  - {kind: wall, name: wall_east, material: wall, from: [15.4, -0.1], to: [15.4, 9.6], height_m: 2.8, thickness_m: 0.2,
     doors: [{at_m: 8.6, width_m: 1.0, height_m: 2.1}]}
  # Partition at x = 10 with two doorways (lintels above them at 2.1 m).
  - {kind: wall, name: partition, material: wall, from: [10.0, 0.0], to: [10.0, 9.5], height_m: 2.8, thickness_m: 0.2,
     doors: [{at_m: 2.0, width_m: 2.2, height_m: 2.1}, {at_m: 7.5, width_m: 2.2, height_m: 2.1}]}
  # Four identical desks in a block inside the loop (west room).
  - {kind: desk, name: desk_1, material: wood, xy: [4.6, 4.2], size: [1.6, 0.8, 0.75]}
  - {kind: desk, name: desk_2, material: wood, xy: [6.4, 4.2], size: [1.6, 0.8, 0.75]}
  - {kind: desk, name: desk_3, material: wood, xy: [4.6, 5.3], size: [1.6, 0.8, 0.75]}
  - {kind: desk, name: desk_4, material: wood, xy: [6.4, 5.3], size: [1.6, 0.8, 0.75]}
  # A desk against the west wall.
  - {kind: desk, name: desk_west, material: wood, xy: [0.6, 4.75], size: [0.8, 1.6, 0.75]}
  # Identical shelves against the south wall, facing north.
  - {kind: shelf, name: shelf_s1, material: wood, xy: [3.0, 0.25], rpy_deg: [0, 0, 90], size: [0.4, 1.2, 2.0], boards: 5}
  - {kind: shelf, name: shelf_s2, material: wood, xy: [5.0, 0.25], rpy_deg: [0, 0, 90], size: [0.4, 1.2, 2.0], boards: 5}
  - {kind: shelf, name: shelf_s3, material: wood, xy: [7.0, 0.25], rpy_deg: [0, 0, 90], size: [0.4, 1.2, 2.0], boards: 5}
  # Identical cabinets side by side against the north wall, facing south.
  - {kind: cabinet, name: cabinet_1, material: steel, xy: [3.0, 9.2], rpy_deg: [0, 0, -90], size: [0.5, 0.8, 1.2]}
  - {kind: cabinet, name: cabinet_2, material: steel, xy: [3.8, 9.2], rpy_deg: [0, 0, -90], size: [0.5, 0.8, 1.2]}
  - {kind: cabinet, name: cabinet_3, material: steel, xy: [4.6, 9.2], rpy_deg: [0, 0, -90], size: [0.5, 0.8, 1.2]}
  # East room: a meeting table inside the loop, shelves and a cabinet along the east wall facing west.
  - {kind: desk, name: meeting_table, material: wood, xy: [10.9, 4.75], size: [0.8, 2.0, 0.75]}
  - {kind: shelf, name: shelf_e1, material: wood, xy: [15.05, 3.0], rpy_deg: [0, 0, 180], size: [0.4, 1.2, 2.0], boards: 5}
  - {kind: shelf, name: shelf_e2, material: wood, xy: [15.05, 5.5], rpy_deg: [0, 0, 180], size: [0.4, 1.2, 2.0], boards: 5}
  - {kind: cabinet, name: cabinet_e, material: steel, xy: [13.0, 0.3], rpy_deg: [0, 0, 90], size: [0.5, 0.8, 1.2]}
  # The same poster twice (north wall of each room) and a different one on the west wall.
  - {kind: poster, name: poster_1, material: poster_sunset, xyz: [7.5, 9.5, 1.2], rpy_deg: [0, 0, -90], size: [0.7, 1.0]}
  - {kind: poster, name: poster_2, material: poster_sunset, xyz: [12.5, 9.5, 1.2], rpy_deg: [0, 0, -90], size: [0.7, 1.0]}
  - {kind: poster, name: poster_3, material: poster_map, xyz: [0.0, 7.5, 1.1], rpy_deg: [0, 0, 0], size: [1.0, 0.7]}
  # Occluders (not in worlds/office.yaml), where the office_query camera looks: people in front of the north
  # cabinets, the north-west poster and the east door, carton stacks by the south-east cabinet and a south shelf.
  - {kind: cylinder, name: person_1, material: clothes, xy: [3.4, 8.75], radius_m: 0.2, height_m: 1.75, on_ground: true}
  - {kind: cylinder, name: person_2, material: clothes, xy: [7.3, 8.9], radius_m: 0.25, height_m: 1.75, on_ground: true}
  - {kind: cylinder, name: person_3, material: clothes, xy: [14.6, 7.8], radius_m: 0.25, height_m: 1.7, on_ground: true}
  - {kind: box, name: cartons_south, material: cardboard, xy: [5.0, 0.7], size: [0.9, 0.4, 1.1], on_ground: true}
  - {kind: box, name: cartons_east, material: cardboard, xy: [14.3, 0.7], size: [0.6, 0.5, 1.0], on_ground: true}
