// Tests for the robot file parser: the shipped Pioneer file, defaults, degree keys, partial overrides through the
// same code path, and bad input reported with file, line and key.
#include "sim/robot/robot_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"

namespace simloc::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-12;

const std::filesystem::path kData = SIMLOC_DATA_DIR;

// Runs `f`, expects an InputError and returns it.
template <typename F>
InputError ExpectInputError(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", 0, "", "");
}

TEST(RobotLoaderTest, ShippedPioneerFileHasThePioneerFigures) {
  const RobotDescription r = LoadRobot(kData / "robots/pioneer2at.yaml");
  EXPECT_EQ(r.name, "pioneer2at");
  EXPECT_NEAR(r.body.size_m.x(), 0.508, kTol);
  EXPECT_NEAR(r.body.size_m.y(), 0.497, kTol);
  EXPECT_NEAR(r.body.size_m.z(), 0.277, kTol);
  EXPECT_NEAR(r.wheels.radius_m, 0.11, kTol);
  EXPECT_NEAR(r.wheels.track_m, 0.40, kTol);
  EXPECT_NEAR(r.wheels.wheelbase_m, 0.26, kTol);
  EXPECT_NEAR(r.limits.max_speed_mps, 0.7, kTol);
  EXPECT_NEAR(r.limits.max_yaw_rate_rps, 140.0 * kPi / 180.0, 1e-12);
  EXPECT_EQ(r.laser.beams, 181);
  EXPECT_NEAR(r.laser.fov_rad, kPi, 1e-12);
  EXPECT_NEAR(r.laser.rate_hz, 75.0, kTol);
  EXPECT_NEAR(r.laser.max_range_m, 80.0, kTol);
  EXPECT_NEAR(r.laser.range_noise_m, 0.01, kTol);
  EXPECT_NEAR(r.imu.rate_hz, 200.0, kTol);
  EXPECT_NEAR(r.odometry.rate_hz, 50.0, kTol);
  EXPECT_EQ(r.camera.width_px, 720);
  EXPECT_EQ(r.camera.height_px, 576);
  EXPECT_NEAR(r.camera.hfov_rad, kPi / 3.0, 1e-12);
  EXPECT_NEAR(r.pan_tilt.tilt_min_rad, -kPi / 4.0, 1e-12);
  // The pan/tilt unit sits on top of the chassis front.
  const double chassis_top = r.body.ground_clearance_m + r.body.size_m.z();
  EXPECT_GT(r.pan_tilt.T_base_pantilt.translation().z(), chassis_top);
  EXPECT_GT(r.pan_tilt.T_base_pantilt.translation().x(), 0.0);
  // Forward camera: the optical axis (z) looks along the base's x.
  EXPECT_NEAR((r.camera.T_base_camera.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.camera.T_base_camera.linear().col(1) + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);  // y down
}

TEST(RobotLoaderTest, EmptyFileGivesTheDefaults) {
  const RobotDescription r = LoadRobotFromString("{}", "robots/mini.yaml");
  const RobotDescription d;
  EXPECT_EQ(r.name, "mini");
  EXPECT_EQ(r.source, "robots/mini.yaml");
  EXPECT_EQ(r.body.size_m, d.body.size_m);
  EXPECT_EQ(r.wheels.max_torque_nm, d.wheels.max_torque_nm);
  EXPECT_EQ(r.laser.beams, d.laser.beams);
  EXPECT_EQ(r.pan_tilt.tilt_max_rad, d.pan_tilt.tilt_max_rad);
  EXPECT_EQ(r.camera.fx_px, 0.0);
}

TEST(RobotLoaderTest, DegreeKeysAndPosesAreConverted) {
  const RobotDescription r = LoadRobotFromString(R"(
pan_tilt:
  mount: {xyz: [0.1, 0.2, 0.3], rpy_deg: [0, 0, 90]}
  tilt_min_deg: -30
  tilt_max_deg: 60
  max_rate_deg_s: 90
laser: {fov_deg: 270, beams: 541}
camera: {fx: 500, fy: 501, cx: 360, cy: 288, distortion: [0.1, -0.2, 0.001, 0.002, 0.03], on_pan_tilt: true}
)");
  EXPECT_NEAR(r.pan_tilt.tilt_min_rad, -kPi / 6, 1e-12);
  EXPECT_NEAR(r.pan_tilt.tilt_max_rad, kPi / 3, 1e-12);
  EXPECT_NEAR(r.pan_tilt.max_rate_rps, kPi / 2, 1e-12);
  EXPECT_NEAR((r.pan_tilt.T_base_pantilt.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(RpyFromRotation(r.pan_tilt.T_base_pantilt.linear()).yaw_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(r.laser.fov_rad, 1.5 * kPi, 1e-12);
  EXPECT_EQ(r.laser.beams, 541);
  EXPECT_EQ(r.camera.fx_px, 500.0);
  EXPECT_EQ(r.camera.cy_px, 288.0);
  EXPECT_EQ(r.camera.k3, 0.03);
  EXPECT_TRUE(r.camera.on_pan_tilt);
}

TEST(RobotLoaderTest, OverridesChangeOnlyTheGivenKeys) {
  RobotDescription r = LoadRobot(kData / "robots/pioneer2at.yaml");
  const RobotDescription before = r;
  const YamlReader scenario = YamlReader::LoadString(R"(
sensors:
  laser: {range_noise_m: 0.05, dropout_probability: 0.1}
  pan_tilt: {tilt_max_deg: 20}
  imu: {rate_hz: 100}
)", "scenarios/test.yaml");
  const YamlReader sensors = scenario.Child("sensors");
  ApplyRobotOverrides(r, sensors);
  sensors.Finish();
  EXPECT_EQ(r.laser.range_noise_m, 0.05);
  EXPECT_EQ(r.laser.dropout_probability, 0.1);
  EXPECT_NEAR(r.pan_tilt.tilt_max_rad, 20.0 * kPi / 180.0, 1e-12);
  EXPECT_EQ(r.imu.rate_hz, 100.0);
  // Untouched keys keep the robot file's values, not the built-in defaults.
  EXPECT_EQ(r.laser.beams, before.laser.beams);
  EXPECT_EQ(r.laser.max_range_m, before.laser.max_range_m);
  EXPECT_EQ(r.pan_tilt.tilt_min_rad, before.pan_tilt.tilt_min_rad);
  EXPECT_EQ(r.wheels.max_torque_nm, before.wheels.max_torque_nm);
  EXPECT_TRUE(r.pan_tilt.T_base_pantilt.isApprox(before.pan_tilt.T_base_pantilt));
}

TEST(RobotLoaderTest, OverridesUseTheSameChecksAndLeaveTheRobotUntouchedOnError) {
  RobotDescription r = LoadRobot(kData / "robots/pioneer2at.yaml");
  const RobotDescription before = r;
  const YamlReader scenario = YamlReader::LoadString("sensors:\n  laser:\n    rate_hz: 10\n    beam: 3\n", "s.yaml");
  const InputError e = ExpectInputError([&] { ApplyRobotOverrides(r, scenario.Child("sensors")); });
  EXPECT_EQ(e.file(), "s.yaml");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "sensors.laser.beam");
  EXPECT_EQ(r.laser.rate_hz, before.laser.rate_hz);

  const YamlReader order = YamlReader::LoadString("sensors:\n  pan_tilt:\n    tilt_min_deg: 50\n", "s.yaml");
  const InputError e2 = ExpectInputError([&] { ApplyRobotOverrides(r, order.Child("sensors")); });
  EXPECT_EQ(e2.key(), "sensors.pan_tilt.tilt_min_deg");
  EXPECT_EQ(e2.line(), 3);
}

TEST(RobotLoaderTest, CameraResponseKeys) {
  RobotDescription r = LoadRobot(kData / "robots/pioneer2at.yaml");
  EXPECT_FALSE(r.camera.auto_exposure);  // off unless asked for
  EXPECT_FALSE(r.camera.motion_blur);
  const YamlReader on = YamlReader::LoadString(
      "sensors:\n  camera:\n    shot_noise: 0.3\n    auto_exposure: {target_mean: 0.4, lag_s: 1.5}\n"
      "    motion_blur: {exposure_time_s: 0.03, samples: 4}\n", "s.yaml");
  ApplyRobotOverrides(r, on.Child("sensors"));
  EXPECT_TRUE(r.camera.auto_exposure);
  EXPECT_DOUBLE_EQ(r.camera.auto_exposure_lag_s, 1.5);
  EXPECT_DOUBLE_EQ(r.camera.shot_noise, 0.3);
  EXPECT_TRUE(r.camera.motion_blur);
  EXPECT_EQ(r.camera.motion_blur_samples, 4);
  const YamlReader bad = YamlReader::LoadString("sensors:\n  camera:\n    motion_blur: {samples: 1}\n", "s.yaml");
  EXPECT_EQ(ExpectInputError([&] { ApplyRobotOverrides(r, bad.Child("sensors")); }).key(),
            "sensors.camera.motion_blur.samples");
  const YamlReader typo = YamlReader::LoadString("sensors:\n  camera:\n    auto_exposure: {target: 0.4}\n", "s.yaml");
  EXPECT_EQ(ExpectInputError([&] { ApplyRobotOverrides(r, typo.Child("sensors")); }).key(),
            "sensors.camera.auto_exposure.target");
}

struct BadCase {
  const char* file;
  int line;
  const char* key;
  const char* reason_part;
};

class BadRobotFileTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadRobotFileTest, ReportsFileLineAndKey) {
  const BadCase& c = GetParam();
  const std::filesystem::path path = kData / "tests/data/bad_robots" / c.file;
  const InputError e = ExpectInputError([&] { LoadRobot(path); });
  EXPECT_EQ(e.file(), path.string());
  EXPECT_EQ(e.line(), c.line) << e.what();
  EXPECT_EQ(e.key(), c.key) << e.what();
  EXPECT_NE(e.reason().find(c.reason_part), std::string::npos) << e.reason();
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadRobotFileTest,
    ::testing::Values(BadCase{"unknown_key.yaml", 5, "laser.fov_degrees", "unknown key"},
                      BadCase{"wrong_type.yaml", 5, "wheels.track_m", "number"},
                      BadCase{"negative_size.yaml", 5, "body.size_m", "must be in [0.05, 10] m"},
                      // Absurd finite values (issue 14): each class has a range with the file's line.
                      BadCase{"absurd_body_height.yaml", 5, "body.size_m[2]", "absurd magnitude"},
                      BadCase{"huge_beams.yaml", 5, "laser.beams", "[2, 20000]"},
                      BadCase{"pan_limit.yaml", 5, "pan_tilt.pan_max_deg", "[-360, 360]"},
                      BadCase{"distortion.yaml", 5, "camera.distortion", "[-10, 10]"},
                      BadCase{"camera_width.yaml", 5, "camera.width", "[2, 8192]"},
                      BadCase{"tilt_order.yaml", 5, "pan_tilt.tilt_max_deg", "must not exceed"},
                      BadCase{"bad_pose.yaml", 4, "pan_tilt.mount.xyz", "3 numbers"}));

TEST(RobotLoaderTest, OtherBadInput) {
  EXPECT_EQ(ExpectInputError([] { LoadRobot("/nonexistent/robot.yaml"); }).reason(), "cannot open file");
  EXPECT_EQ(ExpectInputError([] { LoadRobotFromString("bodyy: {}\n", "r.yaml"); }).key(), "bodyy");
  EXPECT_EQ(ExpectInputError([] { LoadRobotFromString("wheels: {radius_m: -0.1}\n"); }).key(), "wheels.radius_m");
  EXPECT_EQ(ExpectInputError([] { LoadRobotFromString("laser: {dropout_probability: 1.5}\n"); }).key(),
            "laser.dropout_probability");
  EXPECT_EQ(ExpectInputError([] { LoadRobotFromString("laser: {beams: 10.5}\n"); }).key(), "laser.beams");
  EXPECT_EQ(ExpectInputError([] { LoadRobotFromString("camera: {fx: 500}\n"); }).key(), "camera.fy");
  EXPECT_EQ(ExpectInputError([] { LoadRobotFromString("camera: {enabled: maybe}\n"); }).key(), "camera.enabled");
  EXPECT_EQ(ExpectInputError([] { LoadRobotFromString("imu: 5\n"); }).key(), "imu");
  EXPECT_EQ(ExpectInputError([] { LoadRobotFromString("wheels: {radius_m: 0.05}\n"); }).key(), "wheels.radius_m");
  EXPECT_EQ(ExpectInputError([] { LoadRobotFromString("pan_tilt: {mount: {xyz: [0, 0, 0], rpy: [0, 0, 0]}}\n"); })
                .key(),
            "pan_tilt.mount.rpy");
}

TEST(RobotLoaderTest, ValidateRobotCatchesInconsistentStructs) {
  RobotDescription r;
  EXPECT_NO_THROW(ValidateRobot(r));
  r.pan_tilt.pan_min_rad = 1.0;
  r.pan_tilt.pan_max_rad = -1.0;
  EXPECT_THROW(ValidateRobot(r), InputError);
}

}  // namespace
}  // namespace simloc::sim
