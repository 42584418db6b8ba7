# Query images for the office image database (scenarios/office_image_db.yaml): a different route (office_query:
# clockwise where the database lap is anticlockwise, on other columns, plus the x = 8.5 aisle the database
# never drives), so places are seen from other positions and headings; the camera is also pitched 6 degrees
# down. The world is worlds/office_cluttered.yaml: the same office in bad light (low orange sun, almost no
# ambient) with people and carton stacks in front of posters and shelves, which the database does not have.
# `simloc dataset scenarios/office_image_query.yaml --out DIR`.
name: office_image_query
world: office_cluttered
robot: pioneer2at
seed: 4
duration_s: 400
controller:
  waypoints: {path: office_query, speed_mps: 0.4, lookahead_m: 0.8}
pan_tilt: {mode: fixed, tilt_deg: 0}
sensors:
  camera: {rate_hz: 1, mount: {xyz: [0.25, 0.0, 0.33], rpy_deg: [0, 6, 0]}}
outputs: {points_ply: false, scans: false}
