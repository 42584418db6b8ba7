# CI variant of campus_tracking_field: campus_tracking_fast (the first ~50 m of the main loop, 90 s, 500
# particles, 40 beams per update) with the likelihood-field model of campus_tracking_field.
name: campus_tracking_field_fast
world: campus
robot: pioneer2at
seed: 1
duration_s: 90
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {field: {sigma_m: 0.2, alpha_hit: 0.9, alpha_rand: 0.1, max_beams: 40, log_likelihood_scale: 1.0}}
expect:
  position_error_mean_m: {max: 0.3}
  yaw_error_mean_deg: {max: 2}
  converged_within_updates: {max: 20}
