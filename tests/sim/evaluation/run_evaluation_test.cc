// Run evaluation: expectation checks and their messages, and `simloc run` end to end on the tiny test world:
// a localizer section yields metrics.json and pictures, the same seed gives byte-identical metrics, and a
// failing expectation makes the binary exit 1 with a report that says which check failed and by how much.
#include "sim/evaluation/run_evaluation.h"

#include <gtest/gtest.h>

#include <limits>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "localizer/common/pose.h"

namespace simloc::sim {
namespace {

namespace fs = std::filesystem;

TEST(RunEvaluationTest, ExpectationsPassAndFailWithTheMiss) {
  LocalizationMetrics m;
  m.position_error_mean_m = 0.42;
  m.yaw_error_mean_rad = DegToRad(1.0);
  m.converged_after_update = -1;
  m.global_success = false;
  std::vector<Expectation> e(4);
  e[0].metric = "position_error_mean_m";
  e[0].value = 0.3;
  e[1].metric = "yaw_error_mean_deg";
  e[1].value = 2.0;
  e[2].metric = "converged_within_updates";
  e[2].value = 20;
  e[3].metric = "global_success";
  e[3].op = Expectation::Op::kEquals;
  e[3].equals_value = true;
  const auto r = EvaluateExpectations(e, m);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_FALSE(r[0].ok);
  EXPECT_NE(r[0].message.find("measured 0.42"), std::string::npos) << r[0].message;
  EXPECT_NE(r[0].message.find("above the limit by 0.12"), std::string::npos) << r[0].message;
  EXPECT_TRUE(r[1].ok);
  EXPECT_FALSE(r[2].ok);  // never converged
  EXPECT_FALSE(r[3].ok);
  EXPECT_EQ(r[0].name, "position_error_mean_m <= 0.3000");
}

TEST(RunEvaluationTest, EveryKnownMetricHasAValueAndStatusNeverIsInfinitelyLate) {
  LocalizationMetrics m;
  m.status = ComputeStatusMetrics({{0.0, 0, EstimateStatus::kTracking},
                                   {0.5, 1, EstimateStatus::kTracking},
                                   {1.0, 2, EstimateStatus::kLost}},
                                  {0.8});
  for (const auto& [name, is_bool] : KnownExpectationMetrics()) EXPECT_NO_THROW(ExpectationMetricValue(name, m)) << name;
  EXPECT_EQ(ExpectationMetricValue("lost_after_event_updates", m), 1.0);
  EXPECT_DOUBLE_EQ(ExpectationMetricValue("lost_after_event_s", m), 0.2);
  EXPECT_EQ(ExpectationMetricValue("lost_within_updates", m), 2.0);
  EXPECT_EQ(ExpectationMetricValue("final_status_lost", m), 1.0);
  EXPECT_EQ(ExpectationMetricValue("final_status_tracking", m), 0.0);
  EXPECT_EQ(ExpectationMetricValue("tracking_longest_updates", m), 2.0);
  EXPECT_DOUBLE_EQ(ExpectationMetricValue("status_share_tracking", m), 2.0 / 3.0);
  EXPECT_EQ(ExpectationMetricValue("tracking_from_update", m), std::numeric_limits<double>::infinity());
  // No status at all (a run without updates) is not a final status of any kind.
  const LocalizationMetrics none;
  EXPECT_EQ(ExpectationMetricValue("final_status_uncertain", none), 0.0);
  EXPECT_EQ(ExpectationMetricValue("first_tracking_s", none), std::numeric_limits<double>::infinity());
}

struct BinaryRun {
  int exit_code = -1;
  std::string output;
};

BinaryRun RunBinary(const std::string& args) {
  const std::string cmd = std::string(SIMLOC_BINARY) + " " + args + " 2>&1";
  BinaryRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (fgets(buf, sizeof(buf), pipe)) r.output += buf;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// A scenario on the runner's tiny world, written into a temporary folder.
fs::path WriteScenario(const fs::path& dir, const std::string& expect) {
  fs::create_directories(dir);
  const fs::path file = dir / "loc.yaml";
  std::ofstream(file) << "name: loc_eval\n"
                      << "world: " << SIMLOC_DATA_DIR << "/tests/data/scenarios/tiny_world.yaml\n"
                      << "seed: 3\nduration_s: 8\n"
                      << "controller:\n  waypoints: {path: square, speed_mps: 0.5}\n"
                      << "pan_tilt: {mode: fixed, tilt_deg: 0}\n"
                      << "outputs: {points_ply: false, scans: false}\n"
                      << "localizer:\n"
                      << "  map: {build: {kind: mls, source: geometry, cell_m: 0.2}, cache_dir: " << (dir / "cache").string()
                      << "}\n"
                      << "  particles: 200\n"
                      << "  init: {tracking: {sigma_xy_m: 0.2, sigma_yaw_deg: 3}}\n"
                      << "  noise: {beam: {max_beams: 30}}\n"
                      << "expect:\n"
                      << expect;
  return file;
}

TEST(RunEvaluationTest, SimlocRunEvaluatesAndIsDeterministic) {
  const fs::path dir = fs::temp_directory_path() / ("simloc_run_evaluation_test_ok_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const fs::path scenario = WriteScenario(dir, "  position_error_mean_m: {max: 0.5}\n  yaw_error_mean_deg: {max: 5}\n");
  const BinaryRun a = RunBinary("run " + scenario.string() + " --out " + (dir / "a").string() + " --junit " +
                          (dir / "a" / "junit.xml").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_NE(a.output.find("PASS position_error_mean_m <= 0.5000"), std::string::npos) << a.output;
  for (const char* f : {"metrics.json", "timing.json", "trajectory.png", "estimate.tum", "junit.xml"})
    EXPECT_TRUE(fs::exists(dir / "a" / f)) << f;
  std::ifstream in(dir / "a" / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_GT(m["updates"].get<int>(), 5);
  EXPECT_LT(m["position_error_m"]["mean"].get<double>(), 0.5);
  const BinaryRun b = RunBinary("run " + scenario.string() + " --out " + (dir / "b").string() + " --quiet");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  EXPECT_EQ(slurp(dir / "a" / "metrics.json"), slurp(dir / "b" / "metrics.json"));
  EXPECT_EQ(slurp(dir / "a" / "estimate.tum"), slurp(dir / "b" / "estimate.tum"));
  fs::remove_all(dir);
}

TEST(RunEvaluationTest, FailingExpectationExitsOneWithAReadableReport) {
  const fs::path dir = fs::temp_directory_path() / ("simloc_run_evaluation_test_fail_" + std::to_string(getpid()));
  fs::remove_all(dir);
  // Nothing localizes to within 1 mm on average: this expectation must fail.
  const fs::path scenario = WriteScenario(dir, "  position_error_mean_m: {max: 0.001}\n  yaw_error_mean_deg: {max: 10}\n");
  const BinaryRun r = RunBinary("run " + scenario.string() + " --out " + (dir / "out").string() + " --junit " +
                          (dir / "out" / "junit.xml").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL position_error_mean_m <= 0.0010: measured"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("above the limit by"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("PASS yaw_error_mean_deg"), std::string::npos) << r.output;
  std::ifstream junit(dir / "out" / "junit.xml");
  std::stringstream ss;
  ss << junit.rdbuf();
  EXPECT_NE(ss.str().find("<failure"), std::string::npos);
  fs::remove_all(dir);
}

TEST(RunEvaluationTest, BadLocalizerSectionExitsTwo) {
  const fs::path dir = fs::temp_directory_path() / ("simloc_run_evaluation_test_bad_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const fs::path scenario = WriteScenario(dir, "  position_error_mean: {max: 0.3}\n");
  const BinaryRun r = RunBinary("run " + scenario.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("loc.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("position_error_mean"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace simloc::sim
