// RobotDescription: the robot file (robots/*.yaml) as typed, validated parameters with Pioneer 3-AT defaults.
// Body and wheels feed the Bullet model; the sensor sections feed the simulated sensors. Every noise
// parameter lives here and a scenario's `sensors:` section may override any of them. Immutable after loading.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace simloc::sim {

struct BodyParams {
  Eigen::Vector3d size_m{0.508, 0.497, 0.277};  // length (x), width (y), height (z) of the chassis box
  double mass_kg = 12.0;
  double ground_clearance_m = 0.08;  // chassis bottom above the wheel contact plane at rest
};

struct WheelParams {
  double radius_m = 0.11;
  double width_m = 0.09;
  double mass_kg = 0.8;
  double track_m = 0.40;      // lateral distance between left and right wheel centres
  double wheelbase_m = 0.26;  // longitudinal distance between front and rear axles
  double friction = 0.9;      // Coulomb friction coefficient with the ground
  double max_torque_nm = 3.0;  // above the tyres' grip the chassis rears up against walls
};

struct DriveLimits {
  double max_speed_mps = 0.7;
  double max_yaw_rate_rps = 140.0 * 3.14159265358979323846 / 180.0;
  double max_accel_mps2 = 1.0;
};

// The pan/tilt unit and the laser on it. T_base_pantilt is the unit's fixed mount; the laser sits at
// T_pantilt_laser after pan (about z) then tilt (about y, positive = beam plane down) are applied.
struct PanTiltParams {
  Eigen::Isometry3d T_base_pantilt = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_pantilt_laser = Eigen::Isometry3d::Identity();
  double tilt_min_rad = -0.8, tilt_max_rad = 0.8;
  double pan_min_rad = -3.1, pan_max_rad = 3.1;
  double max_rate_rps = 1.0;
  double max_accel_rps2 = 4.0;
  double encoder_resolution_rad = 0.0002;
  double encoder_noise_rad = 0.0003;
};

struct LaserParams {
  int beams = 181;
  double fov_rad = 3.14159265358979323846;  // centred on the laser's x axis
  double rate_hz = 75.0;
  double max_range_m = 80.0;
  double range_noise_m = 0.01;  // Gaussian sigma
  double dropout_probability = 0.0;
};

// A MEMS AHRS: gyros and accelerometers with white noise and drifting biases, and the roll/pitch of its own
// attitude filter (sim/sensors/imu_sensor.h). Noises are densities, as data sheets give them: the white-noise
// sigma of one sample is density * sqrt(rate_hz). Defaults: an industrial MEMS AHRS of the Xsens MTi-3 class
// (gyro 0.007 deg/s/sqrt(Hz), accelerometer about 120 ug/sqrt(Hz), bias instability about 10 deg/h, roll/pitch
// about 0.2 deg static and 0.5 deg dynamic).
struct ImuParams {
  double rate_hz = 200.0;
  double gyro_noise_density_rps_sqrt_hz = 1.2e-4;    // rad/s/sqrt(Hz): 0.007 deg/s/sqrt(Hz)
  double gyro_bias_walk_rps_sqrt_s = 1e-5;           // rad/s/sqrt(s): ~10 deg/h after 100 s
  double gyro_bias_initial_rps = 1e-4;               // sigma of the turn-on bias left after calibration
  double accel_noise_density_mps2_sqrt_hz = 1.2e-3;  // m/s^2/sqrt(Hz): ~120 ug/sqrt(Hz)
  double accel_bias_walk_mps2_sqrt_s = 3e-5;         // m/s^2/sqrt(s)
  double accel_bias_initial_mps2 = 5e-3;             // sigma of the turn-on bias (~0.5 mg)
  // Attitude filter: the accelerometer's gravity direction corrects the integrated gyro with this time constant,
  // so linear and centripetal acceleration tilt the output and gyro bias times this is a steady error.
  double attitude_time_constant_s = 10.0;
};

struct OdometryParams {
  double rate_hz = 50.0;
  int encoder_ticks_per_rev = 500;
  double scale_error_left = 0.01;   // systematic relative error of the left wheel radius
  double scale_error_right = -0.008;
  double track_error = 0.03;        // relative error of the effective track (skid-steer turning)
  double noise_per_tick = 0.5;      // encoder tick noise sigma
};

struct CameraParams {
  bool enabled = true;
  int width_px = 720;
  int height_px = 576;
  double hfov_rad = 60.0 * 3.14159265358979323846 / 180.0;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;  // 0: derived from hfov and resolution
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  double pixel_noise = 2.0;  // Gaussian sigma in 8-bit units (read noise; grows with the exposure's gain)
  // Camera response (sim/sensors/camera_response.h). Defaults: fixed exposure, no shot noise, no blur.
  double shot_noise = 0.0;  // variance per 8-bit unit of brightness: sigma^2 = pixel_noise^2 * exposure + this * value
  bool auto_exposure = false;
  double auto_exposure_target_mean = 0.45;  // wanted mean display brightness, 0..1
  double auto_exposure_lag_s = 0.6;         // time constant of the adaptation
  double auto_exposure_min = 0.25, auto_exposure_max = 16.0;
  bool motion_blur = false;
  double motion_blur_exposure_time_s = 0.02;
  int motion_blur_samples = 5;
  double rate_hz = 0.0;      // 0: only on request
  bool on_pan_tilt = false;
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();  // of the optical frame (z forward)
};

struct RobotDescription {
  std::string name = "pioneer2at";
  std::string source;
  BodyParams body;
  WheelParams wheels;
  DriveLimits limits;
  PanTiltParams pan_tilt;
  LaserParams laser;
  ImuParams imu;
  OdometryParams odometry;
  CameraParams camera;
};

}  // namespace simloc::sim
