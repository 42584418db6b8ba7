# Exact-MLS control of campus_coag_tracking (docs/coag.md, Fig. 16, item 4 of issue 11): COAG with everything
# as in campus_coag_tracking.yaml (612 m route, 1,000 samples, the same sweep, classes, beam model and
# tempering) except the reference map, the exact MLS map from the world geometry (0.1 m) instead of the
# aerial elevation map. Not a ctest (an experiment, like campus_coag_tracking).
name: campus_coag_tracking_mls
world: campus
robot: pioneer2at
seed: 1
duration_s: 1020
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 3, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}  # the control: exact MLS map
  # overhang_run_is_nco, min_co_run_points: the stricter PCO and CO tests (docs/coag.md, "Undersides and grazing ground").
  algorithm: {kind: coag, sweep: {from_deg: 0, to_deg: -45, rate_deg_s: 30},
              coag: {classes: [CO, PCO], overhang_run_is_nco: true, min_co_run_points: 2}}
  particles: 1000
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {preset: coag, log_likelihood_scale: 0.1}}  # tempering: docs/coag.md, "Closed-loop runs"
  use_imu_attitude: true
