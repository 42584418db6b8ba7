# Fault: no scans at all for 15 s (a silent laser, e.g. a cable), then the laser comes back and the filter
# corrects the drift of the outage.
name: laser_silent_fast
world: office
robot: pioneer2at
seed: 1
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
duration_s: 40
events:
  - {at_s: 10, duration_s: 15, laser_outage: {mode: silent}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
expect:
  position_error_mean_over_odometry: {max: 1.5}
  recovered_within_s: {max: 10}
