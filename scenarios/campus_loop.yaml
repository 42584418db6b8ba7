# The campus main loop (~284 m) once at 0.6 m/s with the laser sweeping continuously upwards from level to
# 45 deg up and back, as in COAG (30 deg/s: one up-and-down cycle every ~3.2 s, i.e. every ~2 m driven).
# The run ends when the loop is done (about 8 minutes of simulated time); duration_s is a safety cap.
# The localizer rides along: passive 6-DOF MCL on the exact MLS map (built from the world geometry, cached),
# 1,000 particles, using every scan of the sweep. This is scripts/run's default, so its trajectory.png is the
# first picture a new user sees. Measured (seed 1): 0.057 m mean position error, 0.19 deg mean yaw error.
name: campus_loop
world: campus
robot: pioneer2at
seed: 1
duration_s: 720
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: sweep, sweep_from_deg: 0, sweep_to_deg: -45, rate_deg_s: 30}
outputs: {points_ply: true, scans: true, scans_csv: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}
  algorithm: {kind: passive, sweep: {from_deg: 0, to_deg: -45, rate_deg_s: 30}}
  particles: 1000
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  use_imu_attitude: true
expect:
  position_error_mean_m: {max: 0.3}
  yaw_error_mean_deg: {max: 2}
