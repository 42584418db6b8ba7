# Health test, kidnapped robot: the office tour tracked as in office_tracking_fast, until at 20 s (the robot
# near the east doorway, x ~ 10.3 on the south aisle) the simulator puts the true robot back to x = 4.5 on the
# same aisle, facing the same way. Neither the localizer nor the odometry is told. The localizer, tracking until
# then, must say `lost` within a few updates after the kidnap.
name: health_kidnap
world: office
robot: pioneer2at
seed: 1
duration_s: 30
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
events:
  - {at_s: 20, teleport: {x: 4.5, y: 2.0, yaw_deg: 0}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
expect:
  tracking_longest_updates: {min: 20}
  lost_after_event_updates: {max: 5}
  lost_after_event_s: {max: 3}
