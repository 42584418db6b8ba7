# Control of campus_coag_tracking_fast (docs/coag.md): the same COAG MCL (sweep, Algorithm 1, CO and PCO beams,
# the paper's beam model, 500 samples, 90 s) on the exact MLS map from the world geometry instead of the
# aerial elevation map. It checks the COAG machinery in the default test run: measured 0.13 m mean, 0.42 m
# max, 0.62 deg mean yaw, tracking throughout (seed 1); the thresholds leave about 2x margin.
name: campus_coag_tracking_mls_fast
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
  # overhang_run_is_nco, min_co_run_points: the stricter PCO and CO tests (docs/coag.md, "Undersides and grazing ground").
  algorithm: {kind: coag, sweep: {from_deg: 0, to_deg: -45, rate_deg_s: 30},
              coag: {classes: [CO, PCO], overhang_run_is_nco: true, min_co_run_points: 2}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {preset: coag}}
expect:
  position_error_mean_m: {max: 0.3}
  position_error_max_m: {max: 1.0}
  yaw_error_mean_deg: {max: 1.5}
  status_share_lost: {max: 0.0}
