// The bad-input corpus (tests/data/bad_scenarios/) through the real binary: `simloc run` and `simloc validate`
// must exit 2 (never crash or hang) and the message on stderr must name the file, the line and the key.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/test_support/temp_dir.h"

namespace {

const std::filesystem::path kDataDir = std::filesystem::path(SIMLOC_DATA_DIR) / "tests" / "data";

struct Result {
  int exit_code = -1;
  std::string err;
  std::string out;
};

Result RunBinary(const std::string& args) {
  const simloc::test_support::ScopedTempDir tmp;
  const std::string err_file = (tmp / "stderr.txt").string();
  const std::string out_file = (tmp / "stdout.txt").string();
  const std::string cmd = "timeout 60 " + std::string(SIMLOC_BINARY) + " " + args + " >" + out_file + " 2>" + err_file;
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_file), o(out_file);
  std::stringstream se, so;
  se << e.rdbuf();
  so << o.rdbuf();
  r.err = se.str();
  r.out = so.str();
  return r;
}

struct BadCase {
  const char* file;           // in tests/data/bad_scenarios/
  const char* error_file;     // the file the message must name (a bad world names the world)
  int line;
  const char* key;            // empty: the error has no key (malformed YAML)
};

const BadCase kCases[] = {
    {"malformed_yaml.yaml", "malformed_yaml.yaml", 5, ""},
    {"unknown_key.yaml", "unknown_key.yaml", 6, "turbo_mode"},
    {"wrong_type.yaml", "wrong_type.yaml", 3, "duration_s"},
    {"negative_duration.yaml", "negative_duration.yaml", 3, "duration_s"},
    {"missing_world_file.yaml", "missing_world_file.yaml", 3, "world"},
    {"unknown_world_name.yaml", "unknown_world_name.yaml", 3, "world"},
    {"bad_world_material.yaml", "worlds/unknown_material.yaml", 9, "objects[0].material"},
    {"unknown_controller.yaml", "unknown_controller.yaml", 5, "controller.teleport"},
    {"unknown_sensor_key.yaml", "unknown_sensor_key.yaml", 9, "sensors.laser.wobble_hz"},
    {"unknown_path.yaml", "unknown_path.yaml", 6, "controller.waypoints.path"},
    {"bad_pan_tilt_mode.yaml", "bad_pan_tilt_mode.yaml", 7, "pan_tilt.mode"},
    {"bad_point.yaml", "bad_point.yaml", 8, "controller.waypoints.points[1]"},
    // Caught by `simloc validate` too, before any map is built.
    {"bad_localizer_value.yaml", "bad_localizer_value.yaml", 9, "localizer.converged.max_spread_m"},
    {"bad_expectation.yaml", "bad_expectation.yaml", 10, "expect.position_error_mean_m"},
    {"duplicate_key.yaml", "duplicate_key.yaml", 6, "duration_s"},
    {"deep_nesting.yaml", "deep_nesting.yaml", 3, ""},
    {"bad_c2f_database.yaml", "bad_c2f_database.yaml", 10, "localizer.algorithm.c2f.database"},
    {"bad_mixture_phi.yaml", "bad_mixture_phi.yaml", 10, "localizer.algorithm.mixture.phi"},
    // Absurd finite values (issue 14): blamed where they are written, by `validate` as by `run`.
    {"huge_object.yaml", "worlds/huge_object.yaml", 9, "objects[0].size"},
    {"huge_camera.yaml", "huge_camera.yaml", 9, "sensors.camera.width"},
    {"huge_beams.yaml", "huge_beams.yaml", 8, "sensors.laser.beams"},
    {"absurd_start.yaml", "absurd_start.yaml", 7, "start.x"},
    {"map_too_fine.yaml", "map_too_fine.yaml", 8, "localizer.map.build.cell_m"},
};

class BadScenarioTest : public testing::TestWithParam<BadCase> {};

void ExpectNamesFileLineKey(const std::string& err, const BadCase& c) {
  const std::string where = std::string(c.error_file) + ":" + std::to_string(c.line) + ":";
  EXPECT_NE(err.find(where), std::string::npos) << "stderr: " << err << "expected: " << where;
  if (*c.key != '\0') {
    EXPECT_NE(err.find("key '" + std::string(c.key) + "'"), std::string::npos) << "stderr: " << err;
  }
  EXPECT_EQ(err.find("internal error"), std::string::npos) << err;
}

TEST_P(BadScenarioTest, RunExitsTwoNamingFileLineAndKey) {
  const BadCase& c = GetParam();
  const std::filesystem::path file = kDataDir / "bad_scenarios" / c.file;
  const simloc::test_support::ScopedTempDir tmp;
  const std::filesystem::path out = tmp / "out";
  const Result r = RunBinary("run " + file.string() + " --out " + out.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ExpectNamesFileLineKey(r.err, c);
  EXPECT_FALSE(std::filesystem::exists(out / "groundtruth.tum"));
}

TEST_P(BadScenarioTest, ValidateExitsTwoNamingFileLineAndKey) {
  const BadCase& c = GetParam();
  const Result r = RunBinary("validate " + (kDataDir / "bad_scenarios" / c.file).string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ExpectNamesFileLineKey(r.err, c);
  EXPECT_EQ(r.out.find("ok:"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScenarioTest, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<BadCase>& info) {
                           std::string name = std::filesystem::path(info.param.file).stem().string();
                           return name;
                         });

TEST(CliTest, EveryCorpusFileIsCovered) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDataDir / "bad_scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    bool listed = false;
    for (const BadCase& c : kCases) listed |= entry.path().filename() == c.file;
    EXPECT_TRUE(listed) << entry.path() << " is not in the test table";
  }
  EXPECT_EQ(files, static_cast<int>(std::size(kCases)));
}

TEST(CliTest, ValidateAcceptsGoodFilesAndReportsEachBadOne) {
  const std::string good = (kDataDir / "scenarios" / "short_drive.yaml").string();
  const std::string world = (kDataDir / "scenarios" / "tiny_world.yaml").string();
  const std::string bad = (kDataDir / "bad_scenarios" / "unknown_key.yaml").string();
  const Result ok = RunBinary("validate " + good + " " + world);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("ok: " + good), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("ok: " + world), std::string::npos) << ok.out;
  const Result mixed = RunBinary("validate " + good + " " + bad);
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.out.find("ok: " + good), std::string::npos);
  EXPECT_NE(mixed.err.find("unknown_key.yaml:6"), std::string::npos);
}

TEST(CliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(RunBinary("run").exit_code, 2);
  EXPECT_EQ(RunBinary("run " + (kDataDir / "scenarios" / "short_drive.yaml").string()).exit_code, 2);  // no --out
  const simloc::test_support::ScopedTempDir tmp;
  const std::string never_written = (tmp / "never_written").string();
  EXPECT_EQ(RunBinary("run /no/such/scenario.yaml --out " + never_written).exit_code, 2);
  EXPECT_EQ(RunBinary("validate /no/such/file.yaml").exit_code, 2);
  const std::string good = (kDataDir / "scenarios" / "short_drive.yaml").string();
  EXPECT_EQ(RunBinary("run " + good + " --out " + never_written + " --duration -1").exit_code, 2);
  EXPECT_EQ(RunBinary("run " + good + " --out " + never_written + " --seed minus").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(never_written));
  EXPECT_EQ(RunBinary("bench sim --scenario " + good + " --duration 0").exit_code, 2);
}

TEST(CliTest, RunWritesTheOutputsAndAJUnitReport) {
  const simloc::test_support::ScopedTempDir tmp;
  const std::filesystem::path out = tmp / "run";
  const Result r = RunBinary("run " + (kDataDir / "scenarios" / "short_drive.yaml").string() + " --out " +
                             out.string() + " --duration 1 --junit " + (out / "junit.xml").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"groundtruth.tum", "odometry.tum", "imu.csv", "scans.bin", "points.ply", "run.json", "junit.xml"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
    EXPECT_FALSE(std::filesystem::exists(out / (std::string(f) + ".tmp"))) << f;
  }
  std::ifstream junit(out / "junit.xml");
  std::stringstream ss;
  ss << junit.rdbuf();
  EXPECT_NE(ss.str().find("<testcase classname=\"short_drive\" name=\"run completed\""), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("failures=\"0\""), std::string::npos);
}

}  // namespace
