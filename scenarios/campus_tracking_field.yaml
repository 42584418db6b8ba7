# campus_tracking with the likelihood-field (endpoint) model for the whole run instead of the beam model
# (docs/localizer.md, "The likelihood-field model for a whole run"): the same route, seed, map, tilt, 1,000
# particles and start; each of the update's beams is scored by its endpoint's distance to the nearest surface in
# a 3-D distance field of the map (0.2 m voxels, 2 m truncation), one lookup per beam instead of a ray walk.
# Parameters tuned on seed 1 only (docs/benchmarks.md, "Issue 15, helper C (session 10)"). The thresholds are
# campus_tracking's.
name: campus_tracking_field
world: campus
robot: pioneer2at
seed: 1
duration_s: 720
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 1000
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {field: {sigma_m: 0.2, alpha_hit: 0.9, alpha_rand: 0.1, max_beams: 60, log_likelihood_scale: 1.0}}
  use_imu_attitude: true
expect:
  position_error_mean_m: {max: 0.3}
  yaw_error_mean_deg: {max: 2}
  position_error_max_m: {max: 1.5}
  converged_within_updates: {max: 20}
  tracking_from_update: {max: 10}
  final_status_tracking: {equals: true}
  status_share_lost: {max: 0.0}
