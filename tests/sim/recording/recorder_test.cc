#include "sim/recording/recorder.h"

#include <gtest/gtest.h>

#include <fstream>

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
