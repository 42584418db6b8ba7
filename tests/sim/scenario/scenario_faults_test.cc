// Timed faults of scenario `events:` (issue 14): each changes only its sensor, only inside its window, and a
// run without events is unchanged (the byte-identity tests in scenario_runner_test.cc cover that).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_runner.h"

namespace simloc::sim {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SIMLOC_DATA_DIR) / "tests" / "data" / "scenarios";

// 4 s creeping towards the tiny world's wall with the laser level (every beam ahead hits it).
Scenario Drive(const std::string& events, const std::string& sensors = "") {
  const std::string yaml = "name: faults\nworld: tiny_world.yaml\nseed: 5\nduration_s: 4.0\n"
                           "start: {x: 6, y: 0, yaw_deg: 0}\n"
                           "controller:\n  velocity_script:\n    - {duration_s: 4, v_mps: 0.3}\n"
                           "outputs: {points_ply: false}\n" + sensors + (events.empty() ? "" : "events:\n" + events);
  return LoadScenarioFromString(yaml, (kScenarios / "faults.yaml").string());
}

struct Log : RunSink {
  void OnLaserScan(const LaserScan& scan, const ScanTruth&) override { scans.push_back(scan); }
  void OnImu(const Imu& imu) override { imus.push_back(imu); }
  void OnOdometry(const Odometry& odo, const Eigen::Isometry3d&) override { odometry.push_back(odo); }
  void OnImage(const Image& image, const Eigen::Isometry3d&) override { images.push_back(image); }
  std::vector<LaserScan> scans;
  std::vector<Imu> imus;
  std::vector<Odometry> odometry;
  std::vector<Image> images;
};

Log RunAndLog(const Scenario& s, RunStats* stats = nullptr) {
  Log log;
  ScenarioRunner runner(s);
  runner.AddSink(&log);
  const RunStats& st = runner.Run();
  if (stats) *stats = st;
  return log;
}

int Count(const LaserScan& scan, uint8_t flag) {
  return static_cast<int>(std::count(scan.max_range.begin(), scan.max_range.end(), flag));
}

TEST(ScenarioFaultsTest, LaserOutageDropsEveryBeamOnlyInsideItsWindow) {
  const Log clean = RunAndLog(Drive(""));
  const Log faulty = RunAndLog(Drive("  - {at_s: 1, duration_s: 1.5, laser_outage: {mode: dropouts}}\n"));
  ASSERT_EQ(clean.scans.size(), faulty.scans.size());
  int dead = 0;
  for (std::size_t i = 0; i < faulty.scans.size(); ++i) {
    const LaserScan& a = clean.scans[i];
    const LaserScan& b = faulty.scans[i];
    const bool inside = b.stamp_s >= 1.0 && b.stamp_s < 2.5;
    if (inside) {
      EXPECT_EQ(Count(b, LaserScan::kBeamInvalid), static_cast<int>(b.ranges_m.size())) << b.stamp_s;
      ++dead;
    } else {
      EXPECT_EQ(a.ranges_m, b.ranges_m) << b.stamp_s;  // the laser's noise stream is not shifted
      EXPECT_EQ(a.max_range, b.max_range) << b.stamp_s;
    }
  }
  EXPECT_NEAR(dead, 1.5 * 75, 2);
}

TEST(ScenarioFaultsTest, SilentOutageDeliversNoScans) {
  RunStats st;
  const Log clean = RunAndLog(Drive(""));
  const Log faulty = RunAndLog(Drive("  - {at_s: 1, duration_s: 1, laser_outage: {mode: silent}}\n"), &st);
  EXPECT_NEAR(static_cast<double>(clean.scans.size() - faulty.scans.size()), 75.0, 1.0);
  EXPECT_EQ(st.suppressed_scans, static_cast<int64_t>(clean.scans.size() - faulty.scans.size()));
  for (const LaserScan& s : faulty.scans) EXPECT_FALSE(s.stamp_s >= 1.0 && s.stamp_s < 2.0) << s.stamp_s;
}

TEST(ScenarioFaultsTest, SpuriousReadingsAreShortHitsOnAShareOfTheBeams) {
  const Log clean = RunAndLog(Drive(""));
  const Log faulty = RunAndLog(Drive("  - {at_s: 1, duration_s: 1, laser_spurious: {fraction: 0.25, max_range_m: 1.0}}\n"));
  ASSERT_EQ(clean.scans.size(), faulty.scans.size());
  long changed = 0, beams = 0;
  for (std::size_t i = 0; i < faulty.scans.size(); ++i) {
    if (!(faulty.scans[i].stamp_s >= 1.0 && faulty.scans[i].stamp_s < 2.0)) continue;
    for (std::size_t b = 0; b < faulty.scans[i].ranges_m.size(); ++b) {
      ++beams;
      if (faulty.scans[i].ranges_m[b] != clean.scans[i].ranges_m[b]) {
        ++changed;
        EXPECT_LE(faulty.scans[i].ranges_m[b], 1.0f);
        EXPECT_EQ(faulty.scans[i].max_range[b], LaserScan::kBeamHit);
      }
    }
  }
  ASSERT_GT(beams, 0);
  EXPECT_NEAR(static_cast<double>(changed) / beams, 0.25, 0.03);
  // Seeded: the same scenario gives the same readings.
  const Log again = RunAndLog(Drive("  - {at_s: 1, duration_s: 1, laser_spurious: {fraction: 0.25, max_range_m: 1.0}}\n"));
  for (std::size_t i = 0; i < faulty.scans.size(); ++i) EXPECT_EQ(faulty.scans[i].ranges_m, again.scans[i].ranges_m);
}

TEST(ScenarioFaultsTest, ImuBiasStepIsAddedInsideItsWindow) {
  const Log clean = RunAndLog(Drive(""));
  const Log faulty =
      RunAndLog(Drive("  - {at_s: 1, duration_s: 1, imu_bias_step: {gyro_rad_s: [0, 0, 0.05], accel_mps2: [0.2, 0, 0]}}\n"));
  ASSERT_EQ(clean.imus.size(), faulty.imus.size());
  for (std::size_t i = 0; i < clean.imus.size(); ++i) {
    const double t = clean.imus[i].stamp_s;
    const double expected_dz = t >= 1.0 && t < 2.0 ? 0.05 : 0.0;
    const double expected_dx = t >= 1.0 && t < 2.0 ? 0.2 : 0.0;
    EXPECT_NEAR(faulty.imus[i].angular_velocity_rps.z() - clean.imus[i].angular_velocity_rps.z(), expected_dz, 1e-12);
    EXPECT_NEAR(faulty.imus[i].linear_acceleration_mps2.x() - clean.imus[i].linear_acceleration_mps2.x(), expected_dx, 1e-12);
  }
}

double OdometryX(const Log& log, double t_s) {
  for (const Odometry& o : log.odometry) {
    if (o.stamp_s >= t_s - 1e-9) return o.T_odom_base.translation().x();
  }
  return NAN;
}

TEST(ScenarioFaultsTest, WheelSlipMakesTheOdometryOverReportOnlyDuringTheWindow) {
  const Log clean = RunAndLog(Drive(""));
  const Log faulty = RunAndLog(Drive("  - {at_s: 1, duration_s: 2, wheel_slip: {slip: 0.5}}\n"));
  EXPECT_DOUBLE_EQ(OdometryX(faulty, 0.9), OdometryX(clean, 0.9));
  const double clean_d = OdometryX(clean, 3.0) - OdometryX(clean, 1.0);
  const double faulty_d = OdometryX(faulty, 3.0) - OdometryX(faulty, 1.0);
  EXPECT_NEAR(faulty_d, 1.5 * clean_d, 0.05 * clean_d);
  // After the window the increments are right again (up to the encoders' tick rounding of a shifted count).
  EXPECT_NEAR(OdometryX(faulty, 3.9) - OdometryX(faulty, 3.1), OdometryX(clean, 3.9) - OdometryX(clean, 3.1), 1e-4);
}

TEST(ScenarioFaultsTest, OdometryJumpShiftsThePoseOnceAndKeepsTheIncrements) {
  const Log clean = RunAndLog(Drive(""));
  const Log faulty = RunAndLog(Drive("  - {at_s: 2, odometry_jump: {x_m: 0.0, y_m: 0.7, yaw_deg: 0}}\n"));
  ASSERT_EQ(clean.odometry.size(), faulty.odometry.size());
  for (std::size_t i = 0; i < clean.odometry.size(); ++i) {
    const double dy = faulty.odometry[i].T_odom_base.translation().y() - clean.odometry[i].T_odom_base.translation().y();
    EXPECT_NEAR(dy, clean.odometry[i].stamp_s > 2.0 ? 0.7 : 0.0, 1e-9) << clean.odometry[i].stamp_s;
  }
}

TEST(ScenarioFaultsTest, CameraBlackoutAndOverexposure) {
  const std::string camera = "sensors:\n  camera: {width: 32, height: 24, rate_hz: 4, pixel_noise: 0}\n";
  const Log clean = RunAndLog(Drive("", camera));
  const Log faulty = RunAndLog(Drive("  - {at_s: 1, duration_s: 1, camera_blackout: {}}\n"
                               "  - {at_s: 2.5, duration_s: 1, camera_overexposure: {gain: 3}}\n",
                               camera));
  ASSERT_EQ(clean.images.size(), faulty.images.size());
  ASSERT_GT(clean.images.size(), 10u);
  for (std::size_t i = 0; i < clean.images.size(); ++i) {
    const double t = clean.images[i].stamp_s;
    const std::vector<uint8_t>& a = clean.images[i].rgb;
    const std::vector<uint8_t>& b = faulty.images[i].rgb;
    if (t >= 1.0 && t < 2.0) {
      EXPECT_TRUE(std::all_of(b.begin(), b.end(), [](uint8_t v) { return v == 0; })) << t;
    } else if (t >= 2.5 && t < 3.5) {
      for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(b[k], std::min(255, 3 * a[k])) << t;
    } else {
      EXPECT_EQ(a, b) << t;
    }
  }
}

TEST(ScenarioFaultsTest, EventsAreParsedStrictly) {
  auto key_of = [](const std::string& events) {
    try {
      Drive(events);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("<no error>");
  };
  EXPECT_EQ(key_of("  - {at_s: 1, laser_outage: {}}\n"), "events[0].duration_s");          // a fault needs a window
  EXPECT_EQ(key_of("  - {at_s: 1, duration_s: 1, odometry_jump: {x_m: 1}}\n"), "events[0].duration_s");  // instant
  EXPECT_EQ(key_of("  - {at_s: 1, duration_s: 1, laser_outage: {mode: dead}}\n"), "events[0].laser_outage.mode");
  EXPECT_EQ(key_of("  - {at_s: 1, duration_s: 1, laser_spurious: {fraction: 2}}\n"), "events[0].laser_spurious.fraction");
  EXPECT_EQ(key_of("  - {at_s: 1, duration_s: 1, wheel_slip: {slip: 1e6}}\n"), "events[0].wheel_slip.slip");
  EXPECT_EQ(key_of("  - {at_s: 1, duration_s: 1, imu_bias_step: {gyro_rad_s: [0, 0, 5]}}\n"),
            "events[0].imu_bias_step.gyro_rad_s");
  EXPECT_EQ(key_of("  - {at_s: 1, duration_s: 1, camera_blackout: {}, laser_outage: {}}\n"), "events[0].camera_blackout");
  EXPECT_EQ(key_of("  - {at_s: 1, duration_s: 1, camera_blackout: {bright: 1}}\n"), "events[0].camera_blackout.bright");
  // Two faults may start together.
  EXPECT_EQ(key_of("  - {at_s: 1, duration_s: 1, camera_blackout: {}}\n  - {at_s: 1, duration_s: 2, laser_outage: {}}\n"),
            "<no error>");
}

}  // namespace
}  // namespace simloc::sim
