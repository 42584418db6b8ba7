# campus_tracking_fast on the MLS map built from a mapping run's own scans (`source: scans, scenario:
# campus_mapping`) instead of the exact geometry map: the map the active-MCL paper had (docs/active.md, Fig. 3 on
# the map from scans). Everything else, the expectations too, is campus_tracking_fast's.
name: campus_tracking_fast_scans
world: campus
robot: pioneer2at
seed: 1
duration_s: 90
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  # The MLS map from the scans of a mapping run (campus_mapping: the loop once, the laser sweeping from 30 deg
  # down to 45 deg up), built on first use and cached: what the active-MCL paper localized in. campus_loop's
  # sweep (level to 45 deg up) leaves the ground out of the map and the height error dominates (docs/active.md).
  map: {build: {kind: mls, source: scans, scenario: campus_mapping, cell_m: 0.1}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {max_beams: 40}}
expect:
  position_error_mean_m: {max: 0.3}
  yaw_error_mean_deg: {max: 2}
  converged_within_updates: {max: 20}
