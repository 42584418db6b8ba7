# Fault: the odometry jumps 0.4 m sideways and 8 degrees at 15 s (a glitch in the wheel encoders' integration).
# The motion model takes the jump as motion; the laser must pull the estimate back.
name: odometry_jump_fast
world: office
robot: pioneer2at
seed: 1
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
duration_s: 40
events:
  - {at_s: 15, odometry_jump: {x_m: 0.0, y_m: 0.4, yaw_deg: 8}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
expect:
  recovered_within_s: {max: 10}
