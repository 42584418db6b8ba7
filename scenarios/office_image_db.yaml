# Camera image database of the office (place recognition, like the coarse-to-fine paper's 120-image database
# of a 15.3 x 9.5 m office): one slow lap of the office_tour loop through both rooms with the camera taking a
# picture every 2/3 s, about every 0.2 m, so ~150 images (RGB, depth and the true pose). Build it with
# `simloc dataset scenarios/office_image_db.yaml --out DIR`. The queries are scenarios/office_image_query.yaml.
# The laser holds level; scans are not needed here.
name: office_image_db
world: office
robot: pioneer2at
seed: 3
duration_s: 400
controller:
  waypoints: {path: office_tour, speed_mps: 0.3, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: fixed, tilt_deg: 0}
sensors:
  camera: {rate_hz: 1.5}
outputs: {points_ply: false, scans: false}
