# The COAG paper's baseline "MCL/unclassified": the same MCL, map, particles and beam model as
# campus_coag_tracking, but with the laser held at a fixed 0 deg tilt and every update (each 0.15 m or
# 0.1 rad of odometry) scoring up to 90 beams of the level scan unclassified (the 90 partitions a 180 deg
# COAG sweep can give at most). Figures: docs/coag.md.
name: campus_unclassified_tracking
world: campus
robot: pioneer2at
seed: 1
duration_s: 1020
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 3, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: elevation, source: aerial, cell_m: 0.25}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 1000
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {preset: coag, max_beams: 90, log_likelihood_scale: 0.1}}  # as the COAG runs: docs/coag.md
  use_imu_attitude: true
