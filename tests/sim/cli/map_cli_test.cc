// simloc map / bench raycast / bench mcl on the command line: good input exits 0, bad input (corrupt map file, --cell 0,
// --cell -1, an impossible kind/source pair) exits 2 with a message that names the problem.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/test_support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result RunSimloc(const std::string& args) {
  const std::string cmd = std::string(SIMLOC_BINARY) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class MapCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = tmp_.path();
    std::ofstream(dir_ / "w.yaml") << "name: cli_test\n"
                                      "materials:\n  - {name: concrete}\n"
                                      "terrain:\n  flat: {size: [8, 6], cell_m: 1.0}\n"
                                      "objects:\n  - {kind: box, xyz: [1, 1, 2.5], size: [2, 2, 0.2], material: concrete}\n";
  }
  std::string P(const std::string& name) const { return (dir_ / name).string(); }
  simloc::test_support::ScopedTempDir tmp_;
  fs::path dir_;
};

TEST_F(MapCliTest, BuildInfoRenderAndBenchSucceed) {
  Result r = RunSimloc("map build " + P("w.yaml") + " --kind mls --source geometry --cell 0.1 --out " + P("m.slmap"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("build time"), std::string::npos) << r.output;
  r = RunSimloc("map info " + P("m.slmap"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("checksum:    ok"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("80 x 60 cells"), std::string::npos) << r.output;
  r = RunSimloc("map render " + P("m.slmap") + " --out " + P("m.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(P("m.png")));
  r = RunSimloc("map build " + P("w.yaml") + " --kind elevation --source aerial --out " + P("e.slmap"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunSimloc("bench raycast --map " + P("m.slmap") + " --fans 20 --min-seconds 0.01 --json --dump " + P("d.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"identical_across_threads\": true"), std::string::npos) << r.output;
  std::ifstream dump(P("d.csv"));
  std::string line;
  int lines = 0;
  while (std::getline(dump, line)) ++lines;
  EXPECT_EQ(lines, 2 + 20 * 181);  // comment, header, one line per ray
}

TEST_F(MapCliTest, BenchMclReportsEveryParticleCountAndRejectsBadOnes) {
  ASSERT_EQ(RunSimloc("map build " + P("w.yaml") + " --kind mls --source geometry --cell 0.1 --out " + P("m.slmap")).exit_code, 0);
  Result r = RunSimloc("bench mcl --map " + P("m.slmap") + " --particles 50 100 --beams 31 --global-particles 60 --seconds 0.01 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"\"particles\": 50", "\"particles\": 100", "\"beams\": 31", "\"ms_per_update\"", "\"median_ms_per_update\"",
                          "\"time_per_particle_vs_first\"", "\"correct_rays_per_s\"", "\"cloud\": \"tracking\"",
                          "\"cloud\": \"global\"", "\"particles\": 60", "\"cpu_median_ms_per_update\"",
                          "\"model\": \"beam\"", "\"model\": \"likelihood_field\"", "\"field_bytes\""})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << "\n" << r.output;
  r = RunSimloc("bench mcl --map " + P("m.slmap") + " --particles 0 --seconds 0.01");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--particles"), std::string::npos) << r.output;
  r = RunSimloc("bench mcl --map " + P("m.slmap") + " --global-models octree --seconds 0.01");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--global-models"), std::string::npos) << r.output;
  r = RunSimloc("bench mcl --map " + P("m.slmap") + " --beams 0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(RunSimloc("bench mcl --map " + P("missing.slmap")).exit_code, 2);
}

TEST_F(MapCliTest, CellSizeMustBePositive) {
  for (const std::string& cell : std::vector<std::string>{"0", "-1"}) {
    const Result r = RunSimloc("map build " + P("w.yaml") + " --kind mls --source geometry --cell " + cell + " --out " + P("x.slmap"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--cell"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("must be > 0"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(P("x.slmap")));
  }
}

TEST_F(MapCliTest, CorruptMapFileExitsTwo) {
  ASSERT_EQ(RunSimloc("map build " + P("w.yaml") + " --kind elevation --source geometry --out " + P("e.slmap")).exit_code, 0);
  std::string bytes;
  {
    std::ifstream in(P("e.slmap"), std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  bytes[bytes.size() / 2] ^= 0x10;
  std::ofstream(P("bad.slmap"), std::ios::binary) << bytes;
  for (const std::string& cmd : std::vector<std::string>{"map info ", "map render --out " + P("bad.png") + " ", "bench raycast --map "}) {
    const Result r = RunSimloc(cmd + P("bad.slmap"));
    EXPECT_EQ(r.exit_code, 2) << cmd << r.output;
    EXPECT_NE(r.output.find("checksum"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("bad.slmap"), std::string::npos) << r.output;
  }
  std::ofstream(P("text.slmap")) << "hello";
  const Result r = RunSimloc("map info " + P("text.slmap"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("not a simloc map"), std::string::npos) << r.output;
}

TEST_F(MapCliTest, ImpossibleRequestsExitTwo) {
  EXPECT_EQ(RunSimloc("map build " + P("w.yaml") + " --kind mls --source aerial --out " + P("x.slmap")).exit_code, 2);
  EXPECT_EQ(RunSimloc("map build " + P("w.yaml") + " --kind voxels --source geometry --out " + P("x.slmap")).exit_code, 2);
  EXPECT_EQ(RunSimloc("map build " + P("missing.yaml") + " --kind mls --source geometry --out " + P("x.slmap")).exit_code, 2);
  EXPECT_EQ(RunSimloc("map info " + P("missing.slmap")).exit_code, 2);
}

}  // namespace
