# Fault: the laser dead for 30 s (every beam a dropout), the office tour tracked as in office_tracking_fast.
# Graceful degradation: with no valid beam the filter carries on by odometry, so its error must stay at the
# odometry's level (issue 14: before, the first dead scan pulled the estimate 0.75 m off for good).
name: laser_dead_fast
world: office
robot: pioneer2at
seed: 1
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
duration_s: 40
events:
  - {at_s: 10, duration_s: 30, laser_outage: {mode: dropouts}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
expect:
  position_error_mean_over_odometry: {max: 1.5}
  position_error_max_m: {max: 1.0}
