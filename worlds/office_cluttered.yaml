# office_cluttered: worlds/office.yaml (included) in bad light (the ceiling lights off, a low evening sun
# through the north windows) and with occluders that are not in the image database: three standing people
# and two carton stacks. Used by scenarios/office_image_query.yaml; every occluder is >= 0.8 m (plus half the
# robot) from office_query.
name: office_cluttered
include: office.yaml
lighting:  # bad light: lights off, low orange evening sun (long shadows through the room), dim ambient light
  lamp_level: 0
  sun_direction: [-0.8, -0.4, -0.45]
  sun_color: [0.9, 0.6, 0.35]
  ambient: [0.1, 0.09, 0.09]
  sky_zenith: [0.08, 0.1, 0.22]
  sky_horizon: [0.55, 0.35, 0.25]
materials:
  - {name: clothes, color: [0.2, 0.22, 0.3], roughness: 0.9}
  - {name: shirt_red, color: [0.55, 0.12, 0.1], texture: carpet, texture_scale_m: 0.3, roughness: 0.9}
  - {name: jeans, color: [0.12, 0.16, 0.3], texture: carpet, texture_scale_m: 0.25, texture_seed: 5, roughness: 0.9}
  - {name: skin, color: [0.72, 0.52, 0.42], roughness: 0.7}
  - {name: cardboard, color: [0.6, 0.45, 0.28], roughness: 0.9}
objects:
  # Where the office_query camera looks: people in front of the north
  # cabinets, the north-west poster and the east door, carton stacks by the south-east cabinet and a south shelf.
  - {kind: person, name: person_1, material: clothes, legs_material: jeans, skin_material: skin, xy: [3.4, 8.75],
     rpy_deg: [0, 0, -100], height_m: 1.75}
  - {kind: person, name: person_2, material: shirt_red, legs_material: jeans, skin_material: skin, xy: [7.3, 8.9],
     rpy_deg: [0, 0, -60], height_m: 1.68, arm_swing_deg: 12}
  - {kind: person, name: person_3, material: clothes, legs_material: clothes, skin_material: skin, xy: [14.4, 8.0],
     rpy_deg: [0, 0, 180], height_m: 1.82}
  - {kind: box, name: cartons_south, material: cardboard, xy: [5.0, 0.7], size: [0.9, 0.4, 1.1], on_ground: true}
  - {kind: box, name: cartons_east, material: cardboard, xy: [14.3, 0.7], size: [0.6, 0.5, 1.0], on_ground: true}
