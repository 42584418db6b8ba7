// Tests for the camera in the closed loop: a localizer's image request gets exactly one image at the
// request's tick (stamp, intrinsics, mount, and depth that agrees with the ray caster), periodic capture on the
// exact tick schedule, images never change the rest of the run, and the `controller: {follow: estimate}` key
// makes the waypoint follower steer on the localizer's estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/sensors/camera_sensor.h"
#include "sim/sensors/pan_tilt_unit.h"
#include "sim/physics/physics_world.h"
#include "sim/recording/recorder.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_runner.h"
#include "sim/world/world_raycaster.h"

namespace simloc::sim {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SIMLOC_DATA_DIR) / "tests" / "data" / "scenarios";

// 160 x 120 with the principal point on a pixel centre, so the centre pixel looks along the optical axis.
constexpr const char* kCamera = "{width: 160, height: 120, fx: 120, fy: 120, cx: 80, cy: 60, pixel_noise: 0";

// Standing 5.5 m in front of the tiny world's wall (its face at x = 11.75), creeping towards it for 1 s.
Scenario CameraScenario(const std::string& camera_extra, const std::string& pan_tilt = "{mode: fixed, tilt_deg: 0}",
                        const std::string& extra = "") {
  const std::string yaml = "name: camera_loop\nworld: tiny_world.yaml\nseed: 11\nduration_s: 1.0\n"
                           "start: {x: 6, y: 0, yaw_deg: 0}\n"
                           "controller:\n  velocity_script:\n    - {duration_s: 1, v_mps: 0.2}\n"
                           "pan_tilt: " + pan_tilt + "\n"
                           "sensors:\n  camera: " + std::string(kCamera) + camera_extra + "}\n"
                           "outputs: {points_ply: false}\n" + extra;
  return LoadScenarioFromString(yaml, (kScenarios / "camera_loop.yaml").string());
}

// Asks for one picture once it has seen `after_scans` scans, and stops asking when the picture arrives.
class ImageRequestingLocalizer final : public Localizer {
 public:
  explicit ImageRequestingLocalizer(int after_scans) : after_scans_(after_scans) {}
  void OnOdometry(const Odometry&) override {}
  void OnImu(const Imu&) override {}
  void OnLaserScan(const LaserScan& scan) override {
    ++scans;
    if (scans == after_scans_) request_stamp_s = scan.stamp_s;
  }
  void OnImage(const Image& image) override { images.push_back(image); }
  PoseEstimate Estimate() const override { return {}; }
  SensingRequest NextRequest() const override {
    SensingRequest r;
    if (scans >= after_scans_ && images.empty()) {
      r.id = 1;
      r.capture_image = true;
    }
    return r;
  }
  std::vector<UpdateDiagnostics> TakeDiagnostics() override { return {}; }

  int scans = 0;
  double request_stamp_s = -1.0;
  std::vector<Image> images;

 private:
  int after_scans_;
};

struct ImageLog : RunSink {
  void OnGroundTruth(double stamp_s, const Eigen::Isometry3d& T) override { truth[stamp_s] = T; }
  void OnImage(const Image& image, const Eigen::Isometry3d& T_world_camera) override {
    stamps.push_back(image.stamp_s);
    poses.push_back(T_world_camera);
  }
  std::map<double, Eigen::Isometry3d> truth;
  std::vector<double> stamps;
  std::vector<Eigen::Isometry3d> poses;
};

float CentreDepth(const Image& image) {
  const int w = image.intrinsics.width_px;
  return image.depth_m[static_cast<std::size_t>(60) * w + 80];
}

void ExpectOneRequestedImage(const Scenario& s, double expected_tilt_rad, double min_depth_m, double max_depth_m) {
  ImageRequestingLocalizer localizer(20);
  ScenarioRunner runner(s, &localizer);
  ImageLog log;
  runner.AddSink(&log);
  const RunStats& st = runner.Run();

  ASSERT_EQ(localizer.images.size(), 1u);
  ASSERT_EQ(log.stamps.size(), 1u);
  EXPECT_EQ(st.images, 1);
  EXPECT_EQ(st.requested_images, 1);
  EXPECT_EQ(st.ignored_image_requests, 0);
  EXPECT_GT(st.camera_wall_s, 0.0);
  const Image& img = localizer.images.front();
  // Taken at the tick of the scan after which it was asked for.
  EXPECT_EQ(img.stamp_s, localizer.request_stamp_s);
  EXPECT_EQ(log.stamps.front(), img.stamp_s);
  EXPECT_EQ(img.intrinsics.width_px, 160);
  EXPECT_EQ(img.intrinsics.height_px, 120);
  EXPECT_EQ(img.intrinsics.fx_px, 120.0);
  EXPECT_EQ(img.intrinsics.fy_px, 120.0);
  EXPECT_EQ(img.intrinsics.cx_px, 80.0);
  EXPECT_EQ(img.intrinsics.cy_px, 60.0);
  ASSERT_EQ(img.rgb.size(), 160u * 120u * 3u);
  ASSERT_EQ(img.depth_m.size(), 160u * 120u);
  const Eigen::Isometry3d T_base_camera =
      CameraMount(s.robot.camera, s.robot.pan_tilt, expected_tilt_rad, 0.0);
  EXPECT_TRUE(img.T_base_camera.isApprox(T_base_camera, 1e-6)) << img.T_base_camera.matrix();

  // The sink's camera pose is ground truth at the image's tick times the mount.
  ASSERT_TRUE(log.truth.count(img.stamp_s));
  const Eigen::Isometry3d T_world_camera = log.truth.at(img.stamp_s) * img.T_base_camera;
  EXPECT_TRUE(log.poses.front().isApprox(T_world_camera, 1e-12));

  // The centre pixel's z-depth is the range along the optical axis, as the ray caster sees it.
  const WorldRaycaster caster(s.world);
  const std::optional<RayHit> hit =
      caster.CastFirst(T_world_camera.translation(), T_world_camera.linear().col(2), 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_GT(hit->range_m, min_depth_m);
  EXPECT_LT(hit->range_m, max_depth_m);
  EXPECT_NEAR(CentreDepth(img), hit->range_m, 0.01);
}

TEST(ScenarioRunnerCameraTest, LocalizerRequestGetsExactlyOneImageMatchingTheRayCaster) {
  // Fixed camera, looking at the wall about 5.4 m ahead.
  ExpectOneRequestedImage(CameraScenario(""), 0.0, 4.0, 6.0);
}

TEST(ScenarioRunnerCameraTest, CameraOnThePanTiltUnitLooksDownAtTheGround) {
  // On the head tilted 20 deg down: the optical axis meets the flat ground a few metres ahead.
  const double tilt_rad = DegToRad(20.0);
  ExpectOneRequestedImage(CameraScenario(", on_pan_tilt: true", "{mode: fixed, tilt_deg: 20}"), tilt_rad, 0.5,
                          4.0);
}

TEST(ScenarioRunnerCameraTest, PeriodicCaptureOnTheExactTickSchedule) {
  for (const double rate_hz : {5.0, 7.0}) {
    const Scenario s = CameraScenario(", rate_hz: " + std::to_string(rate_hz));
    ScenarioRunner runner(s);
    ImageLog log;
    runner.AddSink(&log);
    const RunStats& st = runner.Run();
    ASSERT_DOUBLE_EQ(st.sim_time_s, 1.0);
    // duration * rate images after t = 0, plus the one at t = 0 (like every sensor).
    const int64_t expected = static_cast<int64_t>(std::floor(s.duration_s * rate_hz + 1e-9)) + 1;
    EXPECT_EQ(st.images, expected) << rate_hz;
    EXPECT_EQ(st.requested_images, 0);
    ASSERT_EQ(static_cast<int64_t>(log.stamps.size()), expected);
    for (int64_t k = 0; k < expected; ++k) {
      const int64_t tick = static_cast<int64_t>(std::ceil(k * s.physics_hz / rate_hz - 1e-9));
      EXPECT_DOUBLE_EQ(log.stamps[k], tick / s.physics_hz) << "rate " << rate_hz << " image " << k;
    }
  }
}

std::string ReadFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::filesystem::path RecordRun(const Scenario& s, const std::string& name, RunStats* stats) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("simloc_runner_camera_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  RecorderOptions opt;
  opt.points_ply = false;
  Recorder recorder(dir, opt);
  ScenarioRunner runner(s);
  runner.AddSink(&recorder);
  *stats = runner.Run();
  recorder.Close();
  return dir;
}

TEST(ScenarioRunnerCameraTest, ImagesDoNotChangeTheRestOfTheRunAndLaserOnlyRunsNeverRender) {
  Scenario without = LoadScenario(kScenarios / "short_drive.yaml");
  without.duration_s = 1.0;
  Scenario disabled = without;
  disabled.robot.camera.enabled = false;
  disabled.robot.camera.rate_hz = 10.0;  // ignored: the camera is off
  Scenario with = without;
  with.robot.camera.width_px = 160;
  with.robot.camera.height_px = 120;
  with.robot.camera.rate_hz = 10.0;
  RunStats st_without, st_disabled, st_with;
  const std::filesystem::path a = RecordRun(without, "without", &st_without);
  const std::filesystem::path b = RecordRun(disabled, "disabled", &st_disabled);
  const std::filesystem::path c = RecordRun(with, "with", &st_with);
  // The robot file's camera has rate 0 and there is no localizer: no renderer is ever made.
  EXPECT_EQ(st_without.images, 0);
  EXPECT_EQ(st_without.camera_wall_s, 0.0);
  EXPECT_EQ(st_disabled.images, 0);
  EXPECT_EQ(st_disabled.camera_wall_s, 0.0);
  EXPECT_EQ(st_with.images, 11);
  for (const char* file : {"groundtruth.tum", "odometry.tum", "imu.csv", "scans.bin"}) {
    const std::string ref = ReadFile(a / file);
    EXPECT_FALSE(ref.empty()) << file;
    EXPECT_EQ(ref, ReadFile(b / file)) << file;
    EXPECT_EQ(ref, ReadFile(c / file)) << file;
  }
  EXPECT_EQ(st_without.scans, st_with.scans);
  std::filesystem::remove_all(a.parent_path());
}

TEST(ScenarioRunnerCameraTest, RequestsWithTheCameraDisabledAreCountedAndIgnored) {
  // In pan_tilt mode `localizer` the runner polls the requests even without a camera (for the tilt).
  Scenario s = CameraScenario(", enabled: false", "{mode: localizer, tilt_deg: 0}");
  ImageRequestingLocalizer localizer(20);
  ScenarioRunner runner(s, &localizer);
  const RunStats& st = runner.Run();
  EXPECT_TRUE(localizer.images.empty());
  EXPECT_EQ(st.images, 0);
  EXPECT_GT(st.ignored_image_requests, 0);
  EXPECT_EQ(st.camera_wall_s, 0.0);
}

TEST(ScenarioRunnerCameraTest, ALocalizerThatNeverAsksNeverStartsTheRenderer) {
  const Scenario s = CameraScenario("");
  ImageRequestingLocalizer localizer(1 << 30);
  ScenarioRunner runner(s, &localizer);
  const RunStats& st = runner.Run();
  EXPECT_EQ(st.images, 0);
  EXPECT_EQ(st.camera_wall_s, 0.0);
}

// Reports the dead-reckoned pose shifted 0.5 m to the left: a robot steering on it drives 0.5 m right of the route.
class ShiftedOdometryLocalizer final : public Localizer {
 public:
  explicit ShiftedOdometryLocalizer(bool valid) : valid_(valid) {}
  void OnOdometry(const Odometry& o) override { T_odom_base_ = o.T_odom_base; }
  void OnImu(const Imu&) override {}
  void OnLaserScan(const LaserScan& scan) override { stamp_s_ = scan.stamp_s; }
  PoseEstimate Estimate() const override {
    PoseEstimate e;
    e.stamp_s = stamp_s_;
    e.valid = valid_;
    e.T_world_base = MakePose(0, 0.5, 0, 0, 0, 0) * T_world_odom * T_odom_base_;
    return e;
  }
  SensingRequest NextRequest() const override { return {}; }
  std::vector<UpdateDiagnostics> TakeDiagnostics() override { return {}; }
  Eigen::Isometry3d T_world_odom = Eigen::Isometry3d::Identity();

 private:
  bool valid_;
  Eigen::Isometry3d T_odom_base_ = Eigen::Isometry3d::Identity();
  double stamp_s_ = 0.0;
};

double FinalLateralOffset(const std::string& follow, bool valid_estimate, bool force = false) {
  const std::string yaml = "name: follow\nworld: tiny_world.yaml\nseed: 3\nduration_s: 8\n"
                           "controller:\n  waypoints: {points: [[0, 0], [8, 0]], speed_mps: 0.5}\n" +
                           (follow.empty() ? std::string() : "  follow: " + follow + "\n") +
                           "localizer: {anything: {goes: here}}\n";
  const Scenario s = LoadScenarioFromString(yaml, (kScenarios / "follow.yaml").string());
  ShiftedOdometryLocalizer localizer(valid_estimate);
  RunnerParams params;
  params.controller_uses_estimate = force;
  ScenarioRunner runner(s, &localizer, params);
  localizer.T_world_odom = runner.T_world_odom();
  runner.Run();
  EXPECT_GT(runner.physics().T_world_base().translation().x(), 3.0);
  return runner.physics().T_world_base().translation().y();
}

TEST(ScenarioRunnerCameraTest, FollowEstimateSteersOnTheLocalizersEstimate) {
  EXPECT_NEAR(FinalLateralOffset("", true), 0.0, 0.1);               // default: ground truth
  EXPECT_NEAR(FinalLateralOffset("ground_truth", true), 0.0, 0.1);
  EXPECT_NEAR(FinalLateralOffset("estimate", true), -0.5, 0.15);     // the estimate is 0.5 m left of the truth
  EXPECT_NEAR(FinalLateralOffset("", true, /*force=*/true), -0.5, 0.15);
  // Never a valid estimate: dead reckoning from the start, which stays near the route over 4 m.
  EXPECT_NEAR(FinalLateralOffset("estimate", false), 0.0, 0.2);
}

TEST(ScenarioRunnerCameraTest, FollowKeyIsCheckedStrictly) {
  const std::string head = "name: f\nworld: tiny_world.yaml\nduration_s: 1\n";
  const std::string name = (kScenarios / "f.yaml").string();
  auto key_of = [&](const std::string& yaml) -> std::string {
    try {
      LoadScenarioFromString(head + yaml, name);
    } catch (const InputError& e) {
      return e.key();
    }
    return "<no error>";
  };
  EXPECT_EQ(key_of("controller: {waypoints: {points: [[0, 0], [1, 0]]}, follow: sideways}\nlocalizer: {a: 1}\n"),
            "controller.follow");
  EXPECT_EQ(key_of("controller: {waypoints: {points: [[0, 0], [1, 0]]}, follow: estimate}\n"), "controller.follow");
  EXPECT_EQ(key_of("controller: {velocity_script: [{duration_s: 1}], follow: estimate}\nlocalizer: {a: 1}\n"),
            "controller.follow");
  EXPECT_EQ(key_of("controller: {follow: estimate}\nlocalizer: {a: 1}\n"), "controller");
  EXPECT_EQ(key_of("controller: {waypoints: {points: [[0, 0], [1, 0]]}, follow: estimate}\nlocalizer: {a: 1}\n"),
            "<no error>");
  EXPECT_EQ(key_of("controller: {waypoints: {points: [[0, 0], [1, 0]]}}\nphysics_hz: 240\n"
                   "sensors: {camera: {rate_hz: 300}}\n"),
            "physics_hz");
}

}  // namespace
}  // namespace simloc::sim
