# Fault: an IMU bias step for 15 s (0.02 rad/s on the gyro's z axis, 0.3 m/s^2 on x). The localizer takes only
# roll and pitch from the IMU's own attitude filter, so the estimate must stay as good as without it.
name: imu_bias_fast
world: office
robot: pioneer2at
seed: 1
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
duration_s: 40
events:
  - {at_s: 10, duration_s: 15, imu_bias_step: {gyro_rad_s: [0, 0, 0.02], accel_mps2: [0.3, 0, 0]}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
expect:
  position_error_mean_m: {max: 0.15}
