// Robot file parser (see robot_loader.h and docs/formats.md "Robot files"). Every section parser applies the keys
// that are present on top of the current values, so loading a file (on top of the defaults) and overriding from
// a scenario (on top of the loaded robot) are one code path.
#include "sim/robot/robot_loader.h"

#include <cmath>
#include <optional>
#include <string>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"

namespace simloc::sim {
namespace {

// Camera body (x forward, y left, z up) to optical frame (z forward, x right, y down).
Eigen::Matrix3d R_body_optical() {
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return R;
}

// Every robot quantity has a physically sensible range (docs/formats.md, "Value ranges"): a body 1e300 m high
// or a 1e-320 m wheel would reach Bullet, and 1e8 beams would fill the memory.
double Range(const YamlReader& r, std::string_view key, double current, double lo, double hi) {
  return r.GetInRange(key, lo, hi, current);
}
double RangeDeg(const YamlReader& r, std::string_view key, double current_rad, double lo_deg, double hi_deg) {
  return DegToRad(r.GetInRange(key, lo_deg, hi_deg, RadToDeg(current_rad)));
}
int IntRange(const YamlReader& r, std::string_view key, int current, int lo, int hi) {
  return r.GetIntInRange(key, lo, hi, current);
}
constexpr double kMaxMountOffsetM = 10.0;  // a sensor mount further than this from the base frame is a typo

// `key: {xyz: [x, y, z], rpy_deg: [roll, pitch, yaw]}`; either part may be left out to keep its current value.
// `to_frame` post-multiplies the rotation (the camera's optical frame); the file gives the body orientation.
Eigen::Isometry3d Pose(const YamlReader& r, std::string_view key, const Eigen::Isometry3d& current,
                       const Eigen::Matrix3d& to_frame = Eigen::Matrix3d::Identity()) {
  std::optional<YamlReader> c = r.OptionalChild(key);
  if (!c) return current;
  if (!c->IsMap()) r.Fail(key, "expected a mapping with xyz and/or rpy_deg");
  Eigen::Isometry3d T = current;
  if (std::optional<Eigen::VectorXd> xyz = c->OptionalVector("xyz", 3)) {
    if (!(xyz->cwiseAbs().maxCoeff() <= kMaxMountOffsetM)) c->Fail("xyz", "each coordinate must be in [-10, 10] m");
    T.translation() = *xyz;
  }
  if (std::optional<Eigen::VectorXd> rpy = c->OptionalVector("rpy_deg", 3)) {
    if (!(rpy->cwiseAbs().maxCoeff() <= 360.0)) c->Fail("rpy_deg", "each angle must be in [-360, 360] degrees");
    T.linear() = RotationFromRpy({DegToRad((*rpy)[0]), DegToRad((*rpy)[1]), DegToRad((*rpy)[2])}) * to_frame;
  }
  c->Finish();
  return T;
}

void ParseBody(const YamlReader& r, BodyParams& p) {
  if (std::optional<Eigen::VectorXd> size = r.OptionalVector("size_m", 3)) {
    for (int i = 0; i < 3; ++i) {
      if (!((*size)[i] >= 0.05 && (*size)[i] <= 10.0)) r.Fail("size_m", "every size must be in [0.05, 10] m");
    }
    p.size_m = *size;
  }
  p.mass_kg = Range(r, "mass_kg", p.mass_kg, 0.1, 1e4);
  p.ground_clearance_m = Range(r, "ground_clearance_m", p.ground_clearance_m, 1e-3, 2.0);
}

void ParseWheels(const YamlReader& r, WheelParams& p) {
  p.radius_m = Range(r, "radius_m", p.radius_m, 0.01, 2.0);
  p.width_m = Range(r, "width_m", p.width_m, 0.005, 2.0);
  p.mass_kg = Range(r, "mass_kg", p.mass_kg, 0.01, 1000.0);
  p.track_m = Range(r, "track_m", p.track_m, 0.05, 10.0);
  p.wheelbase_m = Range(r, "wheelbase_m", p.wheelbase_m, 0.01, 10.0);
  p.friction = Range(r, "friction", p.friction, 0.01, 10.0);
  p.max_torque_nm = Range(r, "max_torque_nm", p.max_torque_nm, 0.01, 1e5);
}

void ParseLimits(const YamlReader& r, DriveLimits& p) {
  p.max_speed_mps = Range(r, "max_speed_mps", p.max_speed_mps, 0.01, 50.0);
  p.max_yaw_rate_rps = RangeDeg(r, "max_yaw_rate_deg_s", p.max_yaw_rate_rps, 0.1, 3600.0);
  p.max_accel_mps2 = Range(r, "max_accel_mps2", p.max_accel_mps2, 0.01, 100.0);
}

void ParsePanTilt(const YamlReader& r, PanTiltParams& p) {
  p.T_base_pantilt = Pose(r, "mount", p.T_base_pantilt);
  p.T_pantilt_laser = Pose(r, "laser_offset", p.T_pantilt_laser);
  p.tilt_min_rad = RangeDeg(r, "tilt_min_deg", p.tilt_min_rad, -180.0, 180.0);
  p.tilt_max_rad = RangeDeg(r, "tilt_max_deg", p.tilt_max_rad, -180.0, 180.0);
  p.pan_min_rad = RangeDeg(r, "pan_min_deg", p.pan_min_rad, -360.0, 360.0);
  p.pan_max_rad = RangeDeg(r, "pan_max_deg", p.pan_max_rad, -360.0, 360.0);
  p.max_rate_rps = RangeDeg(r, "max_rate_deg_s", p.max_rate_rps, 0.01, 3600.0);
  p.max_accel_rps2 = RangeDeg(r, "max_accel_deg_s2", p.max_accel_rps2, 0.01, 1e5);
  p.encoder_resolution_rad = RangeDeg(r, "encoder_resolution_deg", p.encoder_resolution_rad, 0.0, 10.0);
  p.encoder_noise_rad = RangeDeg(r, "encoder_noise_deg", p.encoder_noise_rad, 0.0, 10.0);
}

// More beams than a real scanner has, times a rate, is memory: 20000 beams x 1000 Hz stays far below a GB/s.
constexpr int kMaxLaserBeams = 20000;

void ParseLaser(const YamlReader& r, LaserParams& p) {
  p.beams = IntRange(r, "beams", p.beams, 2, kMaxLaserBeams);
  p.fov_rad = DegToRad(r.GetInRange("fov_deg", 1e-3, 360.0, RadToDeg(p.fov_rad)));
  p.rate_hz = Range(r, "rate_hz", p.rate_hz, 0.01, 1000.0);
  p.max_range_m = Range(r, "max_range_m", p.max_range_m, 0.1, 1000.0);
  p.range_noise_m = Range(r, "range_noise_m", p.range_noise_m, 0.0, 10.0);
  p.dropout_probability = r.GetInRange("dropout_probability", 0.0, 1.0, p.dropout_probability);
}

void ParseImu(const YamlReader& r, ImuParams& p) {
  p.rate_hz = Range(r, "rate_hz", p.rate_hz, 0.1, 5000.0);
  p.gyro_noise_density_rps_sqrt_hz =
      Range(r, "gyro_noise_density_rad_s_sqrt_hz", p.gyro_noise_density_rps_sqrt_hz, 0.0, 1.0);
  p.gyro_bias_walk_rps_sqrt_s = Range(r, "gyro_bias_walk_rad_s_sqrt_s", p.gyro_bias_walk_rps_sqrt_s, 0.0, 1.0);
  p.gyro_bias_initial_rps = Range(r, "gyro_bias_initial_rad_s", p.gyro_bias_initial_rps, 0.0, 1.0);
  p.accel_noise_density_mps2_sqrt_hz =
      Range(r, "accel_noise_density_mps2_sqrt_hz", p.accel_noise_density_mps2_sqrt_hz, 0.0, 10.0);
  p.accel_bias_walk_mps2_sqrt_s = Range(r, "accel_bias_walk_mps2_sqrt_s", p.accel_bias_walk_mps2_sqrt_s, 0.0, 10.0);
  p.accel_bias_initial_mps2 = Range(r, "accel_bias_initial_mps2", p.accel_bias_initial_mps2, 0.0, 10.0);
  p.attitude_time_constant_s = Range(r, "attitude_time_constant_s", p.attitude_time_constant_s, 0.01, 1e4);
}

void ParseOdometry(const YamlReader& r, OdometryParams& p) {
  p.rate_hz = Range(r, "rate_hz", p.rate_hz, 0.1, 5000.0);
  p.encoder_ticks_per_rev = IntRange(r, "encoder_ticks_per_rev", p.encoder_ticks_per_rev, 1, 10'000'000);
  p.scale_error_left = r.GetInRange("scale_error_left", -0.5, 0.5, p.scale_error_left);
  p.scale_error_right = r.GetInRange("scale_error_right", -0.5, 0.5, p.scale_error_right);
  p.track_error = r.GetInRange("track_error", -0.5, 0.5, p.track_error);
  p.noise_per_tick = Range(r, "noise_per_tick", p.noise_per_tick, 0.0, 100.0);
}

// The same limits as the camera sensor's own check (sim/sensors/camera_sensor.cc), here with the file's line.
constexpr int kMaxCameraPixels = 8192;

void ParseCamera(const YamlReader& r, CameraParams& p) {
  p.enabled = r.Get<bool>("enabled", p.enabled);
  p.width_px = IntRange(r, "width", p.width_px, 2, kMaxCameraPixels);
  p.height_px = IntRange(r, "height", p.height_px, 2, kMaxCameraPixels);
  p.hfov_rad = DegToRad(r.GetInRange("hfov_deg", 1.0, 170.0, RadToDeg(p.hfov_rad)));
  // Explicit intrinsics come together or not at all; 0 means "derive from hfov".
  const bool any_intrinsic = r.Has("fx") || r.Has("fy") || r.Has("cx") || r.Has("cy");
  if (any_intrinsic) {
    for (const char* key : {"fx", "fy", "cx", "cy"}) {
      if (!r.Has(key)) r.Fail(key, "fx, fy, cx and cy must be given together");
    }
    p.fx_px = Range(r, "fx", p.fx_px, 0.01 * p.width_px, 1e6);
    p.fy_px = Range(r, "fy", p.fy_px, 0.01 * p.height_px, 1e6);
    p.cx_px = Range(r, "cx", p.cx_px, 0.0, p.width_px - 1.0);
    p.cy_px = Range(r, "cy", p.cy_px, 0.0, p.height_px - 1.0);
  }
  if (std::optional<Eigen::VectorXd> d = r.OptionalVector("distortion", 5)) {
    if (!(d->cwiseAbs().maxCoeff() <= 10.0)) r.Fail("distortion", "each coefficient must be in [-10, 10]");
    p.k1 = (*d)[0];
    p.k2 = (*d)[1];
    p.p1 = (*d)[2];
    p.p2 = (*d)[3];
    p.k3 = (*d)[4];
  }
  p.pixel_noise = Range(r, "pixel_noise", p.pixel_noise, 0.0, 100.0);
  p.shot_noise = Range(r, "shot_noise", p.shot_noise, 0.0, 100.0);
  if (auto ae = r.OptionalChild("auto_exposure")) {
    p.auto_exposure = ae->Get<bool>("enabled", true);
    p.auto_exposure_target_mean = ae->GetInRange("target_mean", 0.02, 0.98, p.auto_exposure_target_mean);
    p.auto_exposure_lag_s = ae->GetInRange("lag_s", 0.0, 60.0, p.auto_exposure_lag_s);
    p.auto_exposure_min = Range(*ae, "min_exposure", p.auto_exposure_min, 1e-4, 1e4);
    p.auto_exposure_max = Range(*ae, "max_exposure", p.auto_exposure_max, 1e-4, 1e4);
    if (p.auto_exposure_max < p.auto_exposure_min) ae->Fail("max_exposure", "must not be below min_exposure");
    ae->Finish();
  }
  if (auto mb = r.OptionalChild("motion_blur")) {
    p.motion_blur = mb->Get<bool>("enabled", true);
    p.motion_blur_exposure_time_s = mb->GetInRange("exposure_time_s", 1e-4, 1.0, p.motion_blur_exposure_time_s);
    p.motion_blur_samples = mb->Get<int>("samples", p.motion_blur_samples);
    if (p.motion_blur_samples < 2 || p.motion_blur_samples > 32) mb->Fail("samples", "must be 2..32");
    mb->Finish();
  }
  p.rate_hz = Range(r, "rate_hz", p.rate_hz, 0.0, 1000.0);
  p.on_pan_tilt = r.Get<bool>("on_pan_tilt", p.on_pan_tilt);
  p.T_base_camera = Pose(r, "mount", p.T_base_camera, R_body_optical());
}

// Runs `parse` on section `key` when present and rejects its unknown keys.
template <typename Params, typename Parse>
void Section(const YamlReader& top, std::string_view key, Params& params, Parse parse) {
  std::optional<YamlReader> s = top.OptionalChild(key);
  if (!s) return;
  if (!s->IsMap()) top.Fail(key, "expected a mapping of keys to values");
  parse(*s, params);
  s->Finish();
}

void ApplySections(RobotDescription& robot, const YamlReader& r) {
  Section(r, "body", robot.body, ParseBody);
  Section(r, "wheels", robot.wheels, ParseWheels);
  Section(r, "limits", robot.limits, ParseLimits);
  Section(r, "pan_tilt", robot.pan_tilt, ParsePanTilt);
  Section(r, "laser", robot.laser, ParseLaser);
  Section(r, "imu", robot.imu, ParseImu);
  Section(r, "odometry", robot.odometry, ParseOdometry);
  Section(r, "camera", robot.camera, ParseCamera);
}

// Cross-field checks name the key that breaks them, with its line.
void CheckOrdered(const YamlReader& r, const char* section, const char* min_key, const char* max_key, double lo,
                  double hi) {
  if (lo <= hi) return;
  std::optional<YamlReader> s = r.OptionalChild(section);
  const char* key = s && s->Has(max_key) ? max_key : min_key;
  const std::string reason = std::string(min_key) + " must not exceed " + max_key;
  if (s && (s->Has(min_key) || s->Has(max_key))) s->Fail(key, reason);
  throw InputError(r.file(), r.line(), std::string(section) + "." + max_key, reason);
}

void CheckConsistent(const RobotDescription& robot, const YamlReader& r) {
  CheckOrdered(r, "pan_tilt", "tilt_min_deg", "tilt_max_deg", robot.pan_tilt.tilt_min_rad,
               robot.pan_tilt.tilt_max_rad);
  CheckOrdered(r, "pan_tilt", "pan_min_deg", "pan_max_deg", robot.pan_tilt.pan_min_rad, robot.pan_tilt.pan_max_rad);
  const WheelParams& w = robot.wheels;
  const BodyParams& b = robot.body;
  auto fail = [&](const char* section, const char* key, const std::string& reason) {
    std::optional<YamlReader> s = r.OptionalChild(section);
    if (s && s->Has(key)) s->Fail(key, reason);
    throw InputError(r.file(), r.line(), std::string(section) + "." + key, reason);
  };
  if (w.radius_m <= b.ground_clearance_m) {
    fail("wheels", "radius_m", "the wheel radius must exceed the chassis ground clearance");
  }
  if (w.track_m + w.width_m > 2.5 * b.size_m.y()) fail("wheels", "track_m", "track is far wider than the body");
  if (w.wheelbase_m >= b.size_m.x() + 2.0 * w.radius_m) {
    fail("wheels", "wheelbase_m", "wheelbase is longer than the body and wheels allow");
  }
}

}  // namespace

void ApplyRobotOverrides(RobotDescription& robot, const YamlReader& section) {
  if (!section.IsMap()) section.FailHere("expected a mapping of robot sections");
  RobotDescription updated = robot;  // all or nothing: a failed override leaves `robot` untouched
  ApplySections(updated, section);
  CheckConsistent(updated, section);
  robot = std::move(updated);
}

RobotDescription LoadRobotFromString(const std::string& yaml, const std::string& name) {
  const YamlReader r = YamlReader::LoadString(yaml, name);
  RobotDescription robot;
  robot.source = name;
  robot.name = r.Get<std::string>("name", std::filesystem::path(name).stem().string());
  ApplyRobotOverrides(robot, r);
  r.Finish();
  return robot;
}

RobotDescription LoadRobot(const std::filesystem::path& path) {
  const YamlReader r = YamlReader::LoadFile(path);
  RobotDescription robot;
  robot.source = path.string();
  robot.name = r.Get<std::string>("name", path.stem().string());
  ApplyRobotOverrides(robot, r);
  r.Finish();
  return robot;
}

void ValidateRobot(const RobotDescription& robot) {
  const YamlReader empty = YamlReader::LoadString("{}", robot.source.empty() ? "<robot>" : robot.source);
  CheckConsistent(robot, empty);
}

}  // namespace simloc::sim
