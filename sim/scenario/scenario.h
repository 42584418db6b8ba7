// Scenario: one closed-loop experiment as typed, validated data: which world and robot, the seed, how long,
// where the robot starts, how it is driven, how the pan/tilt unit moves, sensor overrides, events (a kidnap) and what to write.
// LoadScenario parses scenarios/*.yaml strictly (format: docs/formats.md, "Scenario files") and also loads the
// world and the robot it names, so a Scenario is complete and self-consistent. The `localizer:` and `expect:`
// sections are kept raw for their own parsers (sim/localizer_config.h), which check them strictly.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/control/controller.h"
#include "sim/robot/robot_description.h"
#include "sim/world/world_description.h"
#include "sim/common/yaml_overrides.h"
#include "sim/common/yaml_reader.h"

namespace simloc::sim {

struct PanTiltSpec {
  enum class Mode { kFixed, kSweep, kLocalizer };
  Mode mode = Mode::kFixed;
  double tilt_rad = 0.0;             // fixed (and localizer mode until the first request)
  double sweep_from_rad = 0.0;       // sweep and stop_scan_go
  double sweep_to_rad = -0.785398163397448;  // -45 deg: upwards, as in COAG
  double rate_rps = 0.5235987755982988;      // 30 deg/s
};

const char* PanTiltModeName(PanTiltSpec::Mode mode);

struct OutputSpec {
  bool points_ply = true;
  bool scans = true;
  bool scans_csv = false;
};

// Something the simulator does to the run at a given time, behind the localizer's back (`events:`,
// docs/formats.md). Instant events: kTeleport (the kidnapped robot: the true robot is put down at
// T_world_base_teleport, x, y and yaw as given, z from `z` or the terrain; PhysicsWorld::Teleport; neither the
// localizer nor the odometry is told) and kOdometryJump (the odometry pose jumps by odometry_jump, in its own
// frame; later increments are right again). Faults over [at_s, at_s + duration_s): kLaserOutage (no scans,
// or every beam a dropout), kLaserSpurious (a share of the beams read short), kCameraBlackout (black images),
// kCameraOverexposure (brightness times a gain), kImuBiasStep (a bias added to the rates and accelerations),
// kWheelSlip (the encoders over-report the wheels' travel by a factor). With no events the run is unchanged.
struct ScenarioEvent {
  enum class Kind { kTeleport, kOdometryJump, kLaserOutage, kLaserSpurious, kCameraBlackout, kCameraOverexposure,
                    kImuBiasStep, kWheelSlip };
  Kind kind = Kind::kTeleport;
  double at_s = 0.0;        // in [0, duration_s); events are in non-decreasing time order
  double duration_s = 0.0;  // faults: the window's length (clipped to the run's end); 0 for instant events
  Eigen::Isometry3d T_world_base_teleport = Eigen::Isometry3d::Identity();
  // teleport `ahrs: carried`: the IMU's attitude filter turns with the robot, as a unit carried to the new place
  // would have seen it (its error stays what it was); default `stale`: it is not told, and converges to the new
  // attitude at its own time constant (docs/formats.md).
  bool teleport_ahrs_carried = false;
  Eigen::Isometry3d odometry_jump = Eigen::Isometry3d::Identity();  // planar: x, y, yaw
  bool laser_silent = false;              // laser_outage mode: silent (no scans) or dropouts (all invalid)
  double spurious_fraction = 0.3;         // laser_spurious: share of beams replaced by a short reading
  double spurious_max_range_m = 2.0;      // ... drawn uniformly in [0.05, max_range_m]
  double overexposure_gain = 4.0;         // camera_overexposure
  Eigen::Vector3d gyro_bias_rps = Eigen::Vector3d::Zero();   // imu_bias_step
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
  double wheel_slip = 0.3;                // wheel_slip: encoders report (1 + slip) x the true wheel rotation

  bool ActiveAt(double t_s) const { return duration_s > 0 && t_s >= at_s && t_s < at_s + duration_s; }
};

const char* ScenarioEventKindName(ScenarioEvent::Kind kind);

// Longest accepted duration_s: keeps the tick count far from integer overflow and a typo from running for years.
inline constexpr double kMaxScenarioDurationS = 1e6;

struct Scenario {
  std::string name;
  std::filesystem::path source;  // the scenario file (empty when built in code)
  uint64_t seed = 0;
  double duration_s = 60.0;
  double physics_hz = 240.0;

  std::filesystem::path world_file;
  WorldDescription world;
  std::filesystem::path robot_file;
  RobotDescription robot;  // with the `sensors:` overrides applied

  // x, y and yaw as given (or the route start); z from `z` or the terrain height. Physics settles the rest.
  Eigen::Isometry3d T_world_base_start = Eigen::Isometry3d::Identity();
  ControllerSpec controller;
  PanTiltSpec pan_tilt;
  OutputSpec outputs;
  std::vector<ScenarioEvent> events;  // `events:`, in time order

  // Reserved sections, recorded raw (their keys are checked by their own parsers).
  std::optional<YamlReader> localizer_section;
  std::optional<YamlReader> expect_section;
};

Scenario LoadScenario(const std::filesystem::path& path);
// Same with `key.path=value` changes applied to the file's YAML before parsing (`simloc run --set`, sweeps).
Scenario LoadScenario(const std::filesystem::path& path, const std::vector<YamlOverride>& overrides);
// Same from text; `name` stands in for the file name in errors and relative world/robot paths are taken
// relative to its directory.
Scenario LoadScenarioFromString(const std::string& yaml, const std::string& name = "<string>");

}  // namespace simloc::sim
