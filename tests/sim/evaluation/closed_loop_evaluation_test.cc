// Closed-loop evaluation: `simloc run` end to end on the tiny test world: a localizer section yields
// metrics.json and pictures, the same seed gives byte-identical metrics, and a failing expectation makes the
// binary exit 1 with a report that says which check failed and by how much.
#include "sim/evaluation/closed_loop_evaluation.h"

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
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

namespace fs = std::filesystem;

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

TEST(ClosedLoopEvaluationTest, SimlocRunEvaluatesAndIsDeterministic) {
  const test_support::ScopedTempDir tmp;
  const fs::path& dir = tmp.path();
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
}

TEST(ClosedLoopEvaluationTest, FailingExpectationExitsOneWithAReadableReport) {
  const test_support::ScopedTempDir tmp;
  const fs::path& dir = tmp.path();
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
}

TEST(ClosedLoopEvaluationTest, BadLocalizerSectionExitsTwo) {
  const test_support::ScopedTempDir tmp;
  const fs::path& dir = tmp.path();
  const fs::path scenario = WriteScenario(dir, "  position_error_mean: {max: 0.3}\n");
  const BinaryRun r = RunBinary("run " + scenario.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("loc.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("position_error_mean"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace simloc::sim
