# CI variant of campus_unclassified_tracking (the COAG baseline): the first ~54 m (90 s), 500 particles.
name: campus_unclassified_tracking_fast
world: campus
robot: pioneer2at
seed: 1
duration_s: 90
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: elevation, source: aerial, cell_m: 0.25}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {preset: coag, max_beams: 90, log_likelihood_scale: 0.1}}  # as the COAG runs: docs/coag.md
  use_imu_attitude: true
expect:  # the baseline tracks here, worse than COAG (seed 1: 2.38 / 4.61 m); the bounds keep it from diverging
  position_error_mean_m: {max: 4.0}
  position_error_max_m: {max: 8.0}
