# campus_people: worlds/campus.yaml (included, unchanged) with five people on and across the main loop
# (issue 14, moving obstacles). People are in no map: a map of this world is the campus's. Used by
# scenarios/faults/people_campus_fast.yaml; reusable as the world of any campus scenario (a soak run: the
# loopers keep walking round, the crossers keep crossing; they pass through each other, and a person who meets
# the robot pushes it aside, counted as person_contact_steps in run.json).
name: campus_people
include: campus.yaml
materials:
  - {name: coat_navy, color: [0.12, 0.14, 0.25], texture: carpet, texture_scale_m: 0.3, roughness: 0.9}
  - {name: jacket_red, color: [0.55, 0.12, 0.1], texture: carpet, texture_scale_m: 0.3, roughness: 0.9}
  - {name: jacket_yellow, color: [0.75, 0.6, 0.1], roughness: 0.8}
  - {name: jumper_green, color: [0.15, 0.35, 0.2], texture: carpet, texture_scale_m: 0.25, texture_seed: 3, roughness: 0.9}
  - {name: jeans, color: [0.12, 0.16, 0.3], texture: carpet, texture_scale_m: 0.25, texture_seed: 5, roughness: 0.9}
  - {name: trousers_grey, color: [0.25, 0.25, 0.27], roughness: 0.9}
  - {name: skin_light, color: [0.72, 0.52, 0.42], roughness: 0.7}
  - {name: skin_dark, color: [0.35, 0.22, 0.15], roughness: 0.7}
people:
  # Along the loop the robot drives (counter-clockwise), 0.9 m inside its centre line, 8 m ahead and faster.
  - {name: loop_ahead, path: main_loop, lateral_offset_m: 0.9, speed_mps: 1.3, start_offset_m: 8,
     material: coat_navy, legs_material: jeans, skin_material: skin_light, height_m: 1.8}
  # Against the robot, 1.0 m outside its centre line: they meet it after about 22 s and 44 s.
  - {name: loop_oncoming, path: main_loop, lateral_offset_m: -1.0, speed_mps: -1.2, start_offset_m: 40,
     material: jacket_red, legs_material: trousers_grey, skin_material: skin_dark, height_m: 1.7}
  - {name: loop_oncoming_2, path: main_loop, lateral_offset_m: -0.9, speed_mps: -1.0, start_offset_m: 70,
     material: jumper_green, legs_material: jeans, skin_material: skin_light, height_m: 1.62}
  # Back and forth across the south road (2.8 m either side of its centre line), in front of the robot.
  - {name: crosser_west, waypoints: [[-25, -29.8], [-25, -24.2]], speed_mps: 0.8, start_offset_m: 0,
     material: jacket_yellow, legs_material: jeans, skin_material: skin_light, height_m: 1.75}
  - {name: crosser_east, waypoints: [[-8, -24.2], [-8, -29.8]], speed_mps: 0.7, start_offset_m: 1.0,
     material: coat_navy, legs_material: trousers_grey, skin_material: skin_dark, height_m: 1.86}
