# Pioneer 2-AT / 3-AT skid-steer robot with a SICK LMS 291 on a pan/tilt unit, an IMU, wheel odometry and a
# forward camera. Format: docs/formats.md, "Robot files". SI units; angles in degrees where the key says _deg.
name: pioneer2at

body:
  size_m: [0.508, 0.497, 0.277]   # length, width, height of the chassis box
  mass_kg: 12.0
  ground_clearance_m: 0.08        # chassis bottom above the wheel-contact plane

wheels:
  radius_m: 0.11
  width_m: 0.09
  mass_kg: 0.8
  track_m: 0.40                   # left-right wheel centre distance
  wheelbase_m: 0.26               # front-rear axle distance
  friction: 0.9                   # tyre-ground Coulomb coefficient
  # Gear-motor stall torque per wheel. It is below the tyres' grip torque (friction * load * radius ~ 3.7 Nm), so
  # the robot stalls against a wall instead of climbing it, yet it climbs a 35 % grade and turns in place.
  max_torque_nm: 3.0

limits:
  max_speed_mps: 0.7
  max_yaw_rate_deg_s: 140
  max_accel_mps2: 1.0

pan_tilt:
  mount: {xyz: [0.17, 0.0, 0.43], rpy_deg: [0, 0, 0]}   # tilt axis on top of the chassis front
  laser_offset: {xyz: [0.0, 0.0, 0.06], rpy_deg: [0, 0, 0]}  # beam-plane centre above the tilt axis
  tilt_min_deg: -45                # positive tilt = beam plane down
  tilt_max_deg: 45
  pan_min_deg: -170
  pan_max_deg: 170
  max_rate_deg_s: 60
  max_accel_deg_s2: 240
  encoder_resolution_deg: 0.0115
  encoder_noise_deg: 0.017

laser:                             # SICK LMS 291: 181 beams at 1 deg over 180 deg
  beams: 181
  fov_deg: 180
  rate_hz: 75
  max_range_m: 80
  range_noise_m: 0.01
  dropout_probability: 0.0

# An industrial MEMS AHRS of the Xsens MTi-3 class (data sheet: gyro noise 0.007 deg/s/sqrt(Hz), accelerometer
# ~120 ug/sqrt(Hz), bias instability ~10 deg/h, roll/pitch ~0.2 deg static, ~0.5 deg dynamic). Noise densities:
# the sigma of one sample is density * sqrt(rate_hz). Roll/pitch come from its complementary filter.
imu:
  rate_hz: 200
  gyro_noise_density_rad_s_sqrt_hz: 1.2e-4
  gyro_bias_walk_rad_s_sqrt_s: 1.0e-5
  gyro_bias_initial_rad_s: 1.0e-4
  accel_noise_density_mps2_sqrt_hz: 1.2e-3
  accel_bias_walk_mps2_sqrt_s: 3.0e-5
  accel_bias_initial_mps2: 5.0e-3
  attitude_time_constant_s: 10

# Odometry calibrated the way a Pioneer's firmware is, to its effective skid-steer track: the simulated robot's
# wheels slip sideways in turns, so it turns ~1.3x less than its wheels say (measured on the campus loop).
# track_error 0.33 is that effective track plus a 3% residual error; the radius errors differ by 0.05%.
# Result: ~13 m / 22 deg off after the 284 m campus loop (4.7% of the distance). With the nominal track the
# odometry ended 73 m / 89 deg off, far worse than a real, calibrated Pioneer.
odometry:
  rate_hz: 50
  encoder_ticks_per_rev: 500
  scale_error_left: 0.01
  scale_error_right: 0.0095
  track_error: 0.33
  noise_per_tick: 0.5

camera:
  enabled: true
  width: 720
  height: 576
  hfov_deg: 60
  distortion: [0, 0, 0, 0, 0]      # k1, k2, p1, p2, k3
  pixel_noise: 2.0
  rate_hz: 0                       # 0: only on request
  on_pan_tilt: false
  mount: {xyz: [0.25, 0.0, 0.33], rpy_deg: [0, 0, 0]}   # camera body (x forward); stored as the optical frame
