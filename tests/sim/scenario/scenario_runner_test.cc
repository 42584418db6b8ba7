// Tests for the closed loop: byte-identical outputs for a seed, independent noise streams, the exact tick
// schedule of every sensor, the scans.bin layout, the localizer wiring (with a fake localizer), the controllers
// driving the physics (pure pursuit stays on the route, stop-scan-go stands still while sweeping) and the
// recorder's atomic files.
#include "sim/scenario/scenario_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "localizer/common/pose.h"
#include "sim/sensors/pan_tilt_unit.h"
#include "sim/physics/physics_world.h"
#include "sim/recording/recorder.h"
#include "sim/scenario/scenario.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SIMLOC_DATA_DIR) / "tests" / "data" / "scenarios";

// A fresh folder inside this test process's own temporary directory (removed at exit).
std::filesystem::path TempDir(const std::string& name) {
  const std::filesystem::path dir = test_support::ProcessTempDir() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::string ReadFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunStats RunToDir(const Scenario& s, const std::filesystem::path& dir, int threads = 1) {
  RecorderOptions opt;
  opt.points_ply = s.outputs.points_ply;
  opt.scans = s.outputs.scans;
  Recorder recorder(dir, opt);
  RunnerParams params;
  params.laser_threads = threads;
  ScenarioRunner runner(s, nullptr, params);
  runner.AddSink(&recorder);
  const RunStats stats = runner.Run();
  recorder.Close();
  return stats;
}

class RunnerFilesTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Scenario s = LoadScenario(kScenarios / "short_drive.yaml");
    stats_ = new RunStats(RunToDir(s, TempDir("a")));
    RunToDir(s, TempDir("b"), 2);
    Scenario other = s;
    other.seed = s.seed + 1;
    RunToDir(other, TempDir("c"));
  }
  static void TearDownTestSuite() { delete stats_; }
  static std::filesystem::path Dir(const std::string& name) { return test_support::ProcessTempDir() / name; }
  static RunStats* stats_;
};
RunStats* RunnerFilesTest::stats_ = nullptr;

TEST_F(RunnerFilesTest, SameSeedGivesByteIdenticalFilesWhateverTheThreadCount) {
  for (const char* f : {"groundtruth.tum", "odometry.tum", "imu.csv", "scans.bin", "points.ply"}) {
    const std::string a = ReadFile(Dir("a") / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, ReadFile(Dir("b") / f)) << f;
  }
}

TEST_F(RunnerFilesTest, ADifferentSeedChangesTheNoiseButNotTheTruth) {
  EXPECT_NE(ReadFile(Dir("a") / "scans.bin"), ReadFile(Dir("c") / "scans.bin"));
  EXPECT_NE(ReadFile(Dir("a") / "odometry.tum"), ReadFile(Dir("c") / "odometry.tum"));
  EXPECT_NE(ReadFile(Dir("a") / "imu.csv"), ReadFile(Dir("c") / "imu.csv"));
  // The controller drives on ground truth and the physics has no noise: the truth does not depend on the seed.
  EXPECT_EQ(ReadFile(Dir("a") / "groundtruth.tum"), ReadFile(Dir("c") / "groundtruth.tum"));
}

TEST_F(RunnerFilesTest, SensorsFollowTheExactTickSchedule) {
  // 3 s at 240 Hz: laser k = 0..225 (75 Hz), IMU 0..600 (200 Hz), odometry 0..150 (50 Hz), all including t = 0.
  EXPECT_EQ(stats_->steps, 720);
  EXPECT_EQ(stats_->scans, 226);
  EXPECT_EQ(stats_->imu_samples, 601);
  EXPECT_EQ(stats_->odometry_samples, 151);
  EXPECT_EQ(stats_->rays, 226 * 181);
  EXPECT_DOUBLE_EQ(stats_->sim_time_s, 3.0);
  // IMU stamps: sample k at tick ceil(k * 1.2), i.e. ticks 0, 2, 3, 4, 5, 6, 8, ...
  std::ifstream imu(Dir("a") / "imu.csv");
  std::string line;
  std::getline(imu, line);
  for (int k = 0; k < 601 && std::getline(imu, line); ++k) {
    const double stamp = std::stod(line.substr(0, line.find(',')));
    const int64_t tick = static_cast<int64_t>(std::ceil(k * 240.0 / 200.0 - 1e-9));
    ASSERT_NEAR(stamp, tick / 240.0, 1e-6) << "sample " << k;
  }
}

TEST_F(RunnerFilesTest, ScanFileHasTheDocumentedLayout) {
  const std::string bin = ReadFile(Dir("a") / "scans.bin");
  ASSERT_GE(bin.size(), 24u);
  EXPECT_EQ(bin.substr(0, 8), "SLSCAN01");
  uint32_t version = 0, beams = 0;
  double max_range = 0;
  std::memcpy(&version, bin.data() + 8, 4);
  std::memcpy(&beams, bin.data() + 12, 4);
  std::memcpy(&max_range, bin.data() + 16, 8);
  EXPECT_EQ(version, 1u);
  ASSERT_EQ(beams, 181u);
  EXPECT_EQ(max_range, 80.0);
  const std::size_t header = 24 + 4 * beams;
  const std::size_t record = 8 * 3 + 8 * 12 + 4 * beams + beams;
  ASSERT_EQ(bin.size(), header + 226 * record);
  float first_angle = 0;
  std::memcpy(&first_angle, bin.data() + 24, 4);
  EXPECT_NEAR(first_angle, -M_PI / 2, 1e-6);
  // Record 5: stamp = tick ceil(5 * 3.2) = 16 -> 1/15 s; the sweep starts at 0 and tilts up (negative).
  const char* rec = bin.data() + header + 5 * record;
  double stamp = 0, tilt = 0;
  std::memcpy(&stamp, rec, 8);
  std::memcpy(&tilt, rec + 8, 8);
  EXPECT_NEAR(stamp, 16.0 / 240.0, 1e-12);
  EXPECT_LT(tilt, 0.0);
  // The PLY header announces exactly the points that follow.
  const std::string ply = ReadFile(Dir("a") / "points.ply");
  const std::size_t end = ply.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  const std::size_t at = ply.find("element vertex ");
  const long vertices = std::stol(ply.substr(at + 15));
  EXPECT_GT(vertices, 1000);
  EXPECT_EQ(ply.size() - (end + 11), static_cast<std::size_t>(vertices) * 16);
}

TEST_F(RunnerFilesTest, GroundTruthIsLoggedAtFiftyHertzAndAtEveryScan) {
  std::set<int64_t> gt_ticks;
  std::ifstream gt(Dir("a") / "groundtruth.tum");
  std::string line;
  while (std::getline(gt, line)) {
    if (line.empty() || line[0] == '#') continue;
    const int64_t tick = std::llround(std::stod(line.substr(0, line.find(' '))) * 240.0);
    EXPECT_TRUE(gt_ticks.insert(tick).second) << "tick logged twice: " << tick;
  }
  for (int64_t k = 0; k <= 150; ++k) EXPECT_TRUE(gt_ticks.count(k * 240 / 50 + (k * 240 % 50 ? 1 : 0))) << k;
  for (int64_t k = 0; k < 226; ++k) {
    EXPECT_TRUE(gt_ticks.count(static_cast<int64_t>(std::ceil(k * 3.2 - 1e-9)))) << "scan " << k;
  }
}

// Counts the messages it gets, checks their order and asks for a fixed tilt once it has seen a few scans.
class FakeLocalizer final : public Localizer {
 public:
  void OnOdometry(const Odometry& o) override { Check(o.stamp_s), ++odometry; }
  void OnImu(const Imu& i) override { Check(i.stamp_s), ++imu; }
  void OnLaserScan(const LaserScan& s) override {
    Check(s.stamp_s);
    ++scans;
    last_tilt_rad = s.tilt_rad;
    last_scan_s = s.stamp_s;
    request_ids.push_back(s.request_id);
    sweep_indices.push_back(s.sweep_index);
  }
  PoseEstimate Estimate() const override {
    PoseEstimate e;
    e.stamp_s = last_scan_s;
    e.valid = scans > 2;
    e.T_world_base = MakePose(scans, 0, 0, 0, 0, 0);
    return e;
  }
  SensingRequest NextRequest() const override {
    SensingRequest r;
    if (scans >= 10) {
      r.id = 1;
      r.tilt_rad = 0.3;
    }
    return r;
  }
  std::vector<UpdateDiagnostics> TakeDiagnostics() override { return {}; }

  void Check(double stamp_s) {
    EXPECT_GE(stamp_s, last_stamp_s);
    last_stamp_s = stamp_s;
  }
  int odometry = 0, imu = 0, scans = 0;
  double last_stamp_s = 0.0, last_scan_s = 0.0, last_tilt_rad = 0.0;
  std::vector<uint64_t> request_ids;
  std::vector<int> sweep_indices;
};

TEST(ScenarioRunnerTest, FeedsTheLocalizerAndFollowsItsSensingRequests) {
  const Scenario s = LoadScenario(kScenarios / "localizer_mode.yaml");
  ASSERT_EQ(s.pan_tilt.mode, PanTiltSpec::Mode::kLocalizer);
  FakeLocalizer fake;
  const std::filesystem::path dir = TempDir("localizer");
  RecorderOptions opt;
  opt.points_ply = false;
  opt.estimate = true;
  Recorder recorder(dir, opt);
  ScenarioRunner runner(s, &fake);
  runner.AddSink(&recorder);
  const RunStats& st = runner.Run();
  recorder.Close();
  EXPECT_EQ(fake.scans, st.scans);
  EXPECT_EQ(fake.imu, st.imu_samples);
  EXPECT_EQ(fake.odometry, st.odometry_samples);
  EXPECT_EQ(st.scans, 151);  // 2 s at 75 Hz, with t = 0
  // The request came after scan 10 (t = 0.13 s); at 1 rad/s the unit is there well before t = 2 s.
  EXPECT_NEAR(fake.last_tilt_rad, 0.3, 0.005);
  EXPECT_NEAR(runner.pan_tilt().state().tilt_rad, 0.3, 1e-9);
  // Scans carry the id of the request the unit executes: none up to the tenth scan, then the fake's id 1; a
  // fixed tilt is no sweep.
  ASSERT_EQ(fake.request_ids.size(), 151u);
  for (int k = 0; k < 151; ++k) {
    EXPECT_EQ(fake.request_ids[k], k < 10 ? 0u : 1u) << "scan " << k;
    EXPECT_EQ(fake.sweep_indices[k], -1);
  }
  // One estimate line per scan once the estimate is valid (from the third scan on): the fake stamps each
  // estimate with its scan, so no two share a stamp.
  std::ifstream est(dir / "estimate.tum");
  std::string line;
  int lines = 0;
  while (std::getline(est, line)) lines += line.empty() || line[0] == '#' ? 0 : 1;
  EXPECT_EQ(lines, st.scans - 2);
  std::filesystem::remove_all(dir);
}

// Pure pursuit around the 6 x 6 m square: finishes the lap and stays near the route.
TEST(ScenarioRunnerTest, PurePursuitDrivesTheClosedSquareAndFinishes) {
  Scenario s = LoadScenario(kScenarios / "short_drive.yaml");
  s.duration_s = 120.0;
  ScenarioRunner runner(s);
  double worst_m = 0.0;
  while (runner.Step()) {
    const Eigen::Vector3d p = runner.physics().T_world_base().translation();
    // Distance to the square's boundary [0, 6] x [0, 6].
    const double dx = std::min(std::abs(p.x()), std::abs(p.x() - 6.0));
    const double dy = std::min(std::abs(p.y()), std::abs(p.y() - 6.0));
    const bool inside_x = p.x() > 0 && p.x() < 6, inside_y = p.y() > 0 && p.y() < 6;
    double d = std::min(inside_y ? dx : std::hypot(dx, dy), inside_x ? dy : std::hypot(dx, dy));
    if (inside_x && !inside_y) d = dy;
    if (inside_y && !inside_x) d = dx;
    worst_m = std::max(worst_m, d);
  }
  EXPECT_TRUE(runner.stats().route_done);
  EXPECT_NEAR(runner.stats().route_progress_m, 24.0, 0.5);
  EXPECT_LT(runner.stats().sim_time_s, 70.0);
  EXPECT_LT(worst_m, 0.5);  // pure pursuit cuts the corners by a fraction of its 1 m lookahead
  EXPECT_LT((runner.physics().T_world_base().translation().head<2>()).norm(), 0.6);
}

TEST(ScenarioRunnerTest, StopScanGoStandsStillWhileTheLaserSweeps) {
  const Scenario s = LoadScenario(kScenarios / "stop_scan_go.yaml");
  ScenarioRunner runner(s);
  int sweeping_steps = 0, sweeps = 0;
  bool was_sweeping = false;
  double max_speed_sweeping = 0.0;
  while (runner.Step()) {
    const bool sweeping = runner.pan_tilt().sweeping();
    if (sweeping) {
      ++sweeping_steps;
      max_speed_sweeping = std::max(max_speed_sweeping, runner.physics().linear_velocity_world_mps().norm());
    }
    if (sweeping && !was_sweeping) ++sweeps;
    was_sweeping = sweeping;
  }
  // 30 s: stops at 2, 4, 6, ... m; each stop about 2 x 1 s of sweeping plus braking.
  EXPECT_GE(sweeps, 3);
  EXPECT_GT(sweeping_steps, 240 * 2 * sweeps - 240);
  EXPECT_LT(max_speed_sweeping, 0.05);
  EXPECT_GT(runner.stats().route_progress_m, 2.0 * sweeps);
}

TEST(ScenarioRunnerTest, OdometryDriftsButStaysNearTheTruthOnAShortScript) {
  const Scenario s = LoadScenario(kScenarios / "velocity_script.yaml");
  const std::filesystem::path dir = TempDir("script");
  RecorderOptions opt;
  opt.points_ply = false;
  opt.scans = false;
  Recorder recorder(dir, opt);
  ScenarioRunner runner(s);
  runner.AddSink(&recorder);
  const RunStats st = runner.Run();
  recorder.Close();
  EXPECT_TRUE(st.route_done);  // the script ended before duration_s
  EXPECT_NEAR(st.sim_time_s, 11.0, 0.01);
  // Poses (x, y, yaw) at a time from a TUM file.
  auto pose_at = [](const std::filesystem::path& f, double t_s) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ss(line);
      double t, x, y, z, qx, qy, qz, qw;
      ss >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
      if (t >= t_s - 1e-9) return Eigen::Vector3d(x, y, 2 * std::atan2(qz, qw));
    }
    return Eigen::Vector3d(Eigen::Vector3d::Constant(NAN));
  };
  const std::filesystem::path odo = dir / "odometry.tum", truth = dir / "groundtruth.tum";
  // Straight 2 m: the odometry's distance is within the robot file's ~1% radius errors plus tyre slip.
  const double odo_d = (pose_at(odo, 4.0) - pose_at(odo, 0.0)).head<2>().norm();
  const double true_d = (pose_at(truth, 4.0) - pose_at(truth, 0.0)).head<2>().norm();
  EXPECT_GT(true_d, 1.8);
  EXPECT_NEAR(odo_d, true_d, 0.03 * true_d);
  // Turning on the spot a skid-steer robot slips sideways on its tyres, so the wheels turn more than the body:
  // the odometry (nominal track) over-estimates the rotation. That drift comes from the physics.
  const double odo_turn = WrapAngle(pose_at(odo, 7.5).z() - pose_at(odo, 4.0).z());
  const double true_turn = WrapAngle(pose_at(truth, 7.5).z() - pose_at(truth, 4.0).z());
  EXPECT_GT(true_turn, 0.5);
  EXPECT_GT(odo_turn, true_turn * 1.05);
  std::filesystem::remove_all(dir);
}

// Ground truth and odometry (in the world, as plotted) of a run, in memory.
struct TrajectorySink : RunSink {
  std::vector<std::pair<double, Eigen::Vector3d>> truth, odometry;
  void OnGroundTruth(double stamp_s, const Eigen::Isometry3d& T_world_base) override {
    truth.emplace_back(stamp_s, T_world_base.translation());
  }
  void OnOdometry(const Odometry& odo, const Eigen::Isometry3d& T_world_odom) override {
    odometry.emplace_back(odo.stamp_s, (T_world_odom * odo.T_odom_base).translation());
  }
};

// Largest step between consecutive samples, and the time it ended at.
std::pair<double, double> LargestJump(const std::vector<std::pair<double, Eigen::Vector3d>>& samples) {
  std::pair<double, double> worst{0.0, -1.0};
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double d = (samples[i].second - samples[i - 1].second).head<2>().norm();
    if (d > worst.first) worst = {d, samples[i].first};
  }
  return worst;
}

TEST(ScenarioRunnerTest, AKidnapMovesTheTruthButNotTheOdometry) {
  const std::string yaml =
      "world: tiny_world.yaml\nduration_s: 6\nstart: {x: -5, y: 0, yaw_deg: 0}\n"
      "controller:\n  velocity_script:\n    - {duration_s: 6, v_mps: 0.5}\n"
      "events:\n  - {at_s: 3, teleport: {x: -8, y: 10, yaw_deg: 90}}\n";
  const Scenario s = LoadScenarioFromString(yaml, (kScenarios / "inline.yaml").string());
  TrajectorySink sink;
  ScenarioRunner runner(s);
  runner.AddSink(&sink);
  runner.Run();
  ASSERT_GT(sink.truth.size(), 100u);
  ASSERT_GT(sink.odometry.size(), 100u);
  // The truth jumps once, at the event (between the samples at 3 s and the next tick), by the kidnap distance.
  const auto [truth_jump_m, truth_jump_at_s] = LargestJump(sink.truth);
  const Eigen::Vector3d before = sink.truth.front().second + Eigen::Vector3d(1.5, 0, 0);  // ~3 s at 0.5 m/s
  EXPECT_NEAR(truth_jump_m, (Eigen::Vector2d(-8, 10) - before.head<2>()).norm(), 0.3);
  EXPECT_GT(truth_jump_at_s, 3.0);  // ground truth at 3 s is still the old place; the next sample is the new one
  EXPECT_LE(truth_jump_at_s, 3.0 + 1.0 / 50.0);
  // After it the robot starts again from a stand at the new place, heading +y (the script goes on).
  const Eigen::Vector3d end = sink.truth.back().second;
  EXPECT_NEAR(end.x(), -8.0, 0.05);
  EXPECT_GT(end.y(), 10.8);
  EXPECT_LT(end.y(), 11.6);
  // The odometry never jumps: the largest step between its 50 Hz samples is what 0.5 m/s covers in 20 ms (plus
  // the encoders' scale error and tyre slip).
  EXPECT_LT(LargestJump(sink.odometry).first, 0.5 * 0.02 * 1.3);
  // It goes on straight along +x from where it was: it does not know of the kidnap.
  const Eigen::Vector3d odo_end = sink.odometry.back().second;
  EXPECT_GT(odo_end.x(), -5.0 + 2.3);
  EXPECT_NEAR(odo_end.y(), 0.0, 0.1);
}

TEST(RecorderTest, AbandonedRecorderLeavesNoFinalFiles) {
  const std::filesystem::path dir = TempDir("abandoned");
  {
    Recorder recorder(dir, RecorderOptions{});
    recorder.OnGroundTruth(0.0, Eigen::Isometry3d::Identity());
  }
  EXPECT_TRUE(std::filesystem::exists(dir));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

// Golden values (FNV-1a 64 of the name, XOR the seed, SplitMix64 finaliser, computed once): a change to the
// derivation changes every recorded run, so it must show up here, not only in the scenario numbers.
TEST(DeriveSeedTest, MatchesTheGoldenValues) {
  EXPECT_EQ(DeriveSeed(1, "laser"), 0x3cc904e0777349ebull);
  EXPECT_EQ(DeriveSeed(1, "imu"), 0x75fbfda294e1d0d3ull);
  EXPECT_EQ(DeriveSeed(2, "laser"), 0xfdc875b0c84a378full);
  EXPECT_EQ(DeriveSeed(14, "localizer"), 0x50d309d22f5d72daull);
  EXPECT_EQ(DeriveSeed(0, ""), 0x4ea0537ff367da6bull);
}

TEST(DeriveSeedTest, EveryStreamAndSeedGetsItsOwnSeed) {
  std::set<uint64_t> seen;
  int pairs = 0;
  for (const char* name : {"laser", "imu", "odometry", "pan_tilt", "camera", "localizer", "aerial_map"}) {
    for (uint64_t seed = 0; seed <= 100; ++seed) {
      seen.insert(DeriveSeed(seed, name));
      ++pairs;
    }
  }
  EXPECT_EQ(static_cast<int>(seen.size()), pairs);
}

}  // namespace
}  // namespace simloc::sim
