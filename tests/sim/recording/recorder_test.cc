#include "sim/recording/recorder.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <stdexcept>

#include "sim/common/ply.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

namespace fs = std::filesystem;

class RecorderTest : public ::testing::Test {
 protected:

  // Three beams straight ahead, left and back; the middle one has no return.
  static LaserScan Scan(double stamp_s) {
    LaserScan scan;
    scan.stamp_s = stamp_s;
    scan.angles_rad = {0.0f, 1.5707963f, 3.1415927f};
    scan.ranges_m = {2.0f, 80.0f, 1.0f};
    scan.max_range = {0, 1, 0};
    return scan;
  }
  simloc::test_support::ScopedTempDir tmp_;
  const fs::path dir_ = tmp_.path() / "run";  // the recorder creates it
};

TEST_F(RecorderTest, PointsPlyHoldsEveryReturnInTheWorldFrameWithItsScanIndex) {
  Recorder recorder(dir_, RecorderOptions{});
  ScanTruth truth;
  truth.T_world_base.translation() = Eigen::Vector3d(10.0, 20.0, 0.5);
  recorder.OnLaserScan(Scan(0.0), truth);
  recorder.OnLaserScan(Scan(0.1), truth);
  EXPECT_FALSE(fs::exists(dir_ / "points.ply")) << "final names appear only at Close()";
  recorder.Close();
  EXPECT_EQ(recorder.points_written(), 4) << "the count must survive Close() (run.json reports it)";
  const PlyMesh ply = ReadPly(dir_ / "points.ply");
  ASSERT_EQ(ply.vertices_m.size(), 4u);
  EXPECT_NEAR(ply.vertices_m[0].x(), 12.0f, 1e-5);
  EXPECT_NEAR(ply.vertices_m[1].x(), 9.0f, 1e-5);
  EXPECT_NEAR(ply.vertices_m[1].y(), 20.0f, 1e-5);
  EXPECT_NEAR(ply.vertices_m[3].z(), 0.5f, 1e-6);
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

// Estimates are stamped with the latest odometry, which comes slower than the scans: a stamp seen twice
// keeps only its latest estimate, so estimate.tum has strictly increasing stamps and no duplicate rows.
TEST_F(RecorderTest, EstimateFileHasOneRowPerStampTheLatest) {
  RecorderOptions options;
  options.estimate = true;
  Recorder recorder(dir_, options);
  const auto estimate = [](double stamp_s, double x_m, bool valid = true) {
    PoseEstimate e;
    e.stamp_s = stamp_s;
    e.valid = valid;
    e.T_world_base.translation() = Eigen::Vector3d(x_m, 0.0, 0.0);
    return e;
  };
  recorder.OnEstimate(estimate(0.0, 9.0, false));  // invalid: never written
  recorder.OnEstimate(estimate(0.1, 1.0));
  recorder.OnEstimate(estimate(0.1, 1.0));          // an exact duplicate
  recorder.OnEstimate(estimate(0.2, 2.0));
  recorder.OnEstimate(estimate(0.2, 2.5));          // same stamp, a later update: this one is kept
  recorder.OnEstimate(estimate(0.3, 3.0));          // the last one is written at Close()
  recorder.Close();
  std::ifstream in(dir_ / "estimate.tum");
  std::vector<std::pair<double, double>> rows;  // t, x
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    double t = 0, x = 0;
    std::istringstream(line) >> t >> x;
    rows.emplace_back(t, x);
  }
  const std::vector<std::pair<double, double>> expected = {{0.1, 1.0}, {0.2, 2.5}, {0.3, 3.0}};
  EXPECT_EQ(rows, expected);
}

TEST_F(RecorderTest, WithoutCloseNoFileAppearsAndNoTemporaryStays) {
  {
    Recorder recorder(dir_, RecorderOptions{});
    recorder.OnLaserScan(Scan(0.0), ScanTruth{});
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

// Any value with dump(indent) will do; the recorder's header needs no JSON library.
struct FakeJson {
  std::string dump(int indent) const { return "{" + std::to_string(indent) + "}"; }
};

TEST_F(RecorderTest, WriteJsonWritesTheDumpWithANewline) {
  Recorder recorder(dir_, RecorderOptions{});
  recorder.WriteJson("run.json", FakeJson{});
  std::ifstream in(dir_ / "run.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "{2}\n");
}

}  // namespace
}  // namespace simloc::sim
