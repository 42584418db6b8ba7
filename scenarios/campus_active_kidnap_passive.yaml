# The passive counterpart of campus_active_kidnap (level laser), for scenarios/sweeps/active_kidnap.yaml.
# Kidnapped robot on the campus loop with the active tilt policy (docs/active.md): tracking with 1,000
# particles, then at 60 s the robot is put down 25 m further along the loop's south edge (same heading); the
# localizer is not told. scripts/experiments/active_kidnap.sh runs it active and passive and measures the time
# to `tracking` again. It has no `recovery:` (global re-initialisation, scenarios/faults/kidnap_campus.yaml), so neither policy is expected to recover; the
# expectations check only that the localizer notices (it says `lost`).
name: campus_active_kidnap_passive
world: campus
robot: pioneer2at
seed: 1
duration_s: 100
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
events:
  - {at_s: 60, teleport: {x: 20.0, y: -27.0, yaw_deg: 0}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 1000
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  use_imu_attitude: true
expect:
  lost_after_event_s: {max: 20}
