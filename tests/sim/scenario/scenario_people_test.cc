// Walking people in the closed loop (issue 14, moving obstacles): the laser sees a person exactly while it
// crosses the beam, the robot's truth is untouched by a person who never reaches it, and two runs of the same
// scenario and seed give byte-identical files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/recording/recorder.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_runner.h"
#include "sim/world/walking_people.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SIMLOC_DATA_DIR) / "tests" / "data" / "scenarios";

// 8 s creeping from (6, 0) towards the wall at x = 12 with the laser level; `world` is tiny_world.yaml or
// people_world.yaml (the same plus a person crossing at x = 9).
Scenario Drive(const std::string& world) {
  const std::string yaml = "name: people\nworld: " + world + "\nseed: 5\nduration_s: 8.0\n"
                           "start: {x: 6, y: 0, yaw_deg: 0}\n"
                           "controller:\n  velocity_script:\n    - {duration_s: 8, v_mps: 0.1}\n"
                           "outputs: {points_ply: false, scans: true}\n";
  return LoadScenarioFromString(yaml, (kScenarios / "people.yaml").string());
}

struct Log : RunSink {
  void OnLaserScan(const LaserScan& scan, const ScanTruth& truth) override {
    scans.push_back(scan);
    truths.push_back(truth);
  }
  std::vector<LaserScan> scans;
  std::vector<ScanTruth> truths;
};

std::string ReadFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ScenarioPeopleTest, TheLaserSeesThePersonWhileItCrossesTheBeam) {
  const Scenario s = Drive("people_world.yaml");
  ASSERT_EQ(s.world.people.size(), 1u);
  Log log;
  ScenarioRunner runner(s);
  runner.AddSink(&log);
  const RunStats& stats = runner.Run();
  EXPECT_EQ(stats.person_contact_steps, 0);
  ASSERT_GT(log.scans.size(), 100u);
  int on_person = 0, on_wall = 0;
  for (std::size_t k = 0; k < log.scans.size(); ++k) {
    const LaserScan& scan = log.scans[k];
    const std::size_t mid = scan.ranges_m.size() / 2;  // the beam straight ahead
    const Eigen::Isometry3d T_world_laser = log.truths[k].T_world_base * log.truths[k].T_base_laser;
    const double y = PersonStateAt(s.world.people[0], s.world.terrain, scan.stamp_s).T_world_person.translation().y();
    const double to_person = 9.0 - T_world_laser.translation().x();
    const double to_wall = 11.75 - T_world_laser.translation().x();
    if (std::abs(y) < 0.1) {
      // The beam is at leg height and the legs swing about the person's line: some beam within +-10 deg
      // (+-0.5 m at 3 m) ends on a leg, nearer than the wall.
      float nearest = scan.max_range_m;
      for (std::size_t i = mid - 10; i <= mid + 10; ++i) nearest = std::min(nearest, scan.ranges_m[i]);
      EXPECT_LT(nearest, to_person + 0.1) << scan.stamp_s;
      ++on_person;
    } else if (std::abs(y) > 0.6) {  // clear of the body and the arms
      EXPECT_NEAR(scan.ranges_m[mid], to_wall, 0.05) << scan.stamp_s;
      ++on_wall;
    }
  }
  EXPECT_GT(on_person, 2);
  EXPECT_GT(on_wall, 100);
}

TEST(ScenarioPeopleTest, SameSeedSameFilesAndThePersonChangesOnlyTheScans) {
  const Scenario with = Drive("people_world.yaml"), without = Drive("tiny_world.yaml");
  auto run = [](const Scenario& s, const std::string& name) {
    const std::filesystem::path dir = test_support::ProcessTempDir() / name;
    std::filesystem::remove_all(dir);
    RecorderOptions opt;
    opt.points_ply = false;
    opt.scans = true;
    Recorder recorder(dir, opt);
    ScenarioRunner runner(s);
    runner.AddSink(&recorder);
    runner.Run();
    recorder.Close();
    return dir;
  };
  const std::filesystem::path a = run(with, "people_a"), b = run(with, "people_b"), c = run(without, "people_c");
  for (const char* f : {"groundtruth.tum", "odometry.tum", "imu.csv", "scans.bin"}) {
    const std::string bytes = ReadFile(a / f);
    EXPECT_FALSE(bytes.empty()) << f;
    EXPECT_EQ(bytes, ReadFile(b / f)) << f;
  }
  // The person never touches the robot: the same truth as without it; only what the laser saw differs.
  EXPECT_EQ(ReadFile(a / "groundtruth.tum"), ReadFile(c / "groundtruth.tum"));
  EXPECT_NE(ReadFile(a / "scans.bin"), ReadFile(c / "scans.bin"));
}

}  // namespace
}  // namespace simloc::sim
