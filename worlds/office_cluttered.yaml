# office_cluttered: worlds/office.yaml (included) in bad light and with occluders that are not in the image
# database: people-sized cylinders and carton stacks. Used by scenarios/office_image_query.yaml; every occluder
# is >= 0.8 m (plus half the robot) from office_query.
name: office_cluttered
include: office.yaml
lighting:  # bad light: low orange evening sun (long shadows through the room), half the ambient light
  sun_direction: [-0.8, -0.4, -0.45]
  sun_color: [0.9, 0.6, 0.35]
  ambient: [0.27, 0.25, 0.24]
  sky_zenith: [0.08, 0.1, 0.22]
  sky_horizon: [0.55, 0.35, 0.25]
materials:
  - {name: clothes, color: [0.2, 0.22, 0.3], roughness: 0.9}
  - {name: cardboard, color: [0.6, 0.45, 0.28], roughness: 0.9}
objects:
  # Where the office_query camera looks: people in front of the north
  # cabinets, the north-west poster and the east door, carton stacks by the south-east cabinet and a south shelf.
  - {kind: cylinder, name: person_1, material: clothes, xy: [3.4, 8.75], radius_m: 0.2, height_m: 1.75, on_ground: true}
  - {kind: cylinder, name: person_2, material: clothes, xy: [7.3, 8.9], radius_m: 0.25, height_m: 1.75, on_ground: true}
  - {kind: cylinder, name: person_3, material: clothes, xy: [14.6, 7.8], radius_m: 0.25, height_m: 1.7, on_ground: true}
  - {kind: box, name: cartons_south, material: cardboard, xy: [5.0, 0.7], size: [0.9, 0.4, 1.1], on_ground: true}
  - {kind: box, name: cartons_east, material: cardboard, xy: [14.3, 0.7], size: [0.6, 0.5, 1.0], on_ground: true}
