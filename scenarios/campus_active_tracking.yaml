# Active MCL (docs/active.md) on campus_tracking: the same run, the laser tilt chosen after every update by the
# expected information gain over the particle clusters (11 tilts, 20 deg up to 10 deg down; positive tilt = down).
# Full-size experiment (Fig. 3): scripts/experiments/active_fig3.sh.
name: campus_active_tracking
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
  algorithm: {kind: active, gain: fast}   # 11 tilts -20 (up) .. +10 (down) deg in 3 deg steps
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
