# Position tracking around the campus main loop (283.9 m) with passive 6-DOF MCL on the exact MLS map (from
# the world geometry, 0.1 m cells), 1,000 particles as in the active-MCL paper. The localizer drives the
# pan/tilt unit (mode: localizer) with a fixed tilt of 0 deg: level beams see the vertical structure
# (facades, trunks, walls) that the active-MCL paper found to matter, and the rolling terrain where it rises.
# The filter starts around the true start pose (0.3 m, 5 deg). Thresholds: the paper-level targets
# (<= 0.3 m, <= 2 deg mean) with the measured values and their margin noted in docs/localizer.md. Health: a
# correct run must say `tracking` from the first few updates to the end and never `lost` (the whole loop in the
# long label; its first 90 s in the default run, tests/scenarios/health.cmake).
name: campus_tracking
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
  use_imu_attitude: true
expect:
  position_error_mean_m: {max: 0.3}
  yaw_error_mean_deg: {max: 2}
  position_error_max_m: {max: 1.5}
  converged_within_updates: {max: 20}
  tracking_from_update: {max: 10}
  final_status_tracking: {equals: true}
  status_share_lost: {max: 0.0}
