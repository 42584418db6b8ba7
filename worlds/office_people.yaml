# office_people: worlds/office.yaml (included, unchanged) with four people walking in it (issue 14, moving
# obstacles; issue 16, people), as in the coarse-to-fine paper's populated office. People are not in any map
# (a map of this world is the office's map, tests/sim/mapping/map_builder_test.cc): the laser and the camera
# see them, the localizer must cope. Used by scenarios/faults/people_office_fast.yaml; reusable as the world of
# any office scenario. Routes keep clear of the furniture; the people pass through each other.
name: office_people
include: office.yaml
materials:
  - {name: coat_navy, color: [0.12, 0.14, 0.25], texture: carpet, texture_scale_m: 0.3, roughness: 0.9}
  - {name: shirt_red, color: [0.55, 0.12, 0.1], texture: carpet, texture_scale_m: 0.3, roughness: 0.9}
  - {name: shirt_white, color: [0.8, 0.8, 0.76], roughness: 0.85}
  - {name: jumper_green, color: [0.15, 0.35, 0.2], texture: carpet, texture_scale_m: 0.25, texture_seed: 3, roughness: 0.9}
  - {name: jeans, color: [0.12, 0.16, 0.3], texture: carpet, texture_scale_m: 0.25, texture_seed: 5, roughness: 0.9}
  - {name: trousers_grey, color: [0.25, 0.25, 0.27], roughness: 0.9}
  - {name: skin_light, color: [0.72, 0.52, 0.42], roughness: 0.7}
  - {name: skin_dark, color: [0.35, 0.22, 0.15], roughness: 0.7}
people:
  # Round the desk block, clockwise: along its south side (y = 2.9) it walks towards the robot on the tour's
  # south row (y = 2) and passes it 0.3 m apart.
  - {name: desk_walker, waypoints: [[3.3, 2.9], [3.3, 6.7], [7.8, 6.7], [7.8, 2.9]], closed: true, speed_mps: 0.6,
     start_offset_m: 10.0, material: coat_navy, legs_material: trousers_grey, skin_material: skin_light, height_m: 1.78}
  # Up and down the aisle between the desks and the partition (x = 8.8), across both rows of the tour: it
  # crosses the south row 3-4 m ahead of the robot at about 8 s and 11 s.
  - {name: aisle_crosser, waypoints: [[8.8, 1.0], [8.8, 8.6]], speed_mps: 0.7, start_offset_m: 8.5,
     material: shirt_red, legs_material: jeans, skin_material: skin_dark, height_m: 1.7}
  # East room: up and down beside the tour's east column (x = 13.7, the robot drives x = 12.5), towards it.
  - {name: east_walker, waypoints: [[13.7, 1.2], [13.7, 8.3]], speed_mps: 0.9, start_offset_m: 3.0,
     material: jumper_green, legs_material: jeans, skin_material: skin_light, height_m: 1.65}
  # On the tour itself, 6 m ahead of the robot's start and faster than it (0.9 against 0.4 m/s): always in
  # front of the laser, never caught up in a 40 s run (it would lap the robot after ~50 s).
  - {name: tour_walker, path: office_tour, speed_mps: 0.9, start_offset_m: 6.0,
     material: shirt_white, legs_material: trousers_grey, skin_material: skin_light, height_m: 1.84}
