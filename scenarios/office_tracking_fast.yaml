# CI variant of office_tracking: 40 s of the tour (~16 m), 500 particles.
name: office_tracking_fast
world: office
robot: pioneer2at
seed: 1
duration_s: 40
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
expect:
  position_error_mean_m: {max: 0.15}
  yaw_error_mean_deg: {max: 2}
  converged_within_updates: {max: 20}
