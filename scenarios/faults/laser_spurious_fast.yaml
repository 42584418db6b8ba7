# Fault: for 10 s a quarter of the beams read short (0.05 - 2 m: dust, rain, a hand in front of the sensor).
# The beam model's short-reading term must keep the estimate on track.
name: laser_spurious_fast
world: office
robot: pioneer2at
seed: 1
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
duration_s: 40
events:
  - {at_s: 10, duration_s: 10, laser_spurious: {fraction: 0.25, max_range_m: 2.0}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
expect:
  position_error_mean_m: {max: 0.3}
  recovered_within_s: {max: 10}
