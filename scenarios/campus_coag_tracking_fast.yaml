# CI variant of campus_coag_tracking: the first ~54 m of the main loop (90 s), 500 particles; same aerial map,
# sweep, classes and model. Thresholds: docs/coag.md (measured value and margin).
name: campus_coag_tracking_fast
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
  # overhang_run_is_nco, min_co_run_points: the stricter PCO and CO tests (docs/coag.md, "Undersides and grazing ground").
  algorithm: {kind: coag, sweep: {from_deg: 0, to_deg: -45, rate_deg_s: 30},
              coag: {classes: [CO, PCO], overhang_run_is_nco: true, min_co_run_points: 2}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {preset: coag, log_likelihood_scale: 0.1}}  # tempering: docs/coag.md, "Closed-loop runs"
expect:
  position_error_mean_m: {max: 2.0}
  position_error_max_m: {max: 5.0}
