# COAG tracking (the COAG paper, Section 4.3) on the campus, against the aerial elevation map (0.25 m cells,
# survey errors: docs/maps.md). The laser sweeps from level to 45 deg up and back (30 deg/s); each half-sweep
# is one update: its points are put in a level frame (IMU roll/pitch, odometry during the sweep), classified
# by Algorithm 1 (2 deg partitions) and only the CO and PCO features are scored, by the beam model with the
# paper's parameters (preset coag: alpha_obst 0.05, alpha_rand 0.001, alpha_max 0.005, sigma^2 1 m^2, 30 m).
# 4-state MCL: x, y, yaw estimated; z from the map, roll and pitch from the IMU. 1,000 particles as the paper.
# Route: the 283.9 m main loop driven 2.15 times (1,020 s at 0.6 m/s = 612 m), the >= 600 m the paper drove
# (a repeated loop, not a new 600 m route). Baseline: campus_unclassified_tracking.yaml. Figures: docs/coag.md.
name: campus_coag_tracking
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
  # overhang_run_is_nco, min_co_run_points: the stricter PCO and CO tests (docs/coag.md, "Undersides and grazing ground").
  algorithm: {kind: coag, sweep: {from_deg: 0, to_deg: -45, rate_deg_s: 30},
              coag: {classes: [CO, PCO], overhang_run_is_nco: true, min_co_run_points: 2}}
  particles: 1000
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {preset: coag, log_likelihood_scale: 0.1}}  # tempering: docs/coag.md, "Closed-loop runs"
  use_imu_attitude: true
expect:
  position_error_mean_m: {max: 2.0}
  position_error_max_m: {max: 5.0}
