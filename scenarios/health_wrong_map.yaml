# Health test, wrong map: the robot drives the office tour while its localizer holds the map of another world
# (sym_hall, a symmetric hall of the same size class), started on the true start pose as in tracking. No pose
# of that map explains the office's scans, so the localizer must say `lost` within a few updates and keep
# saying it (instead of `valid` with a small spread, which it did before it had a status).
name: health_wrong_map
world: office
robot: pioneer2at
seed: 1
duration_s: 15
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05, world: sym_hall}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
expect:
  lost_within_updates: {max: 5}
  final_status_lost: {equals: true}
  status_share_tracking: {max: 0.1}   # the first update or two, before the misfit is established (measured 2 of 39)
