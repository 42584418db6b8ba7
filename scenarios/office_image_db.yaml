# Camera image database of the office: one lap of the office_tour loop with the camera taking a picture every
# second (RGB, depth and the true pose), for building a place-recognition database with
# `simloc dataset scenarios/office_image_db.yaml --out DIR`. The laser holds level; scans are not needed here.
name: office_image_db
world: office
robot: pioneer2at
seed: 3
duration_s: 400
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: fixed, tilt_deg: 0}
sensors:
  camera: {rate_hz: 1}
outputs: {points_ply: false, scans: false}
