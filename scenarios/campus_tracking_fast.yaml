# CI variant of campus_tracking: the first ~50 m of the main loop (90 s at 0.6 m/s), 500 particles, 40
# beams per update. Same map and tilt as the full run.
name: campus_tracking_fast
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
  noise: {beam: {max_beams: 40}}
expect:
  position_error_mean_m: {max: 0.3}
  yaw_error_mean_deg: {max: 2}
  converged_within_updates: {max: 20}
