// Datasets: what the writer puts on disk, the loader reads back (bytes, millimetre depth, poses, calibration).
#include <gtest/gtest.h>

#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/sensors/camera_sensor.h"
#include "sim/recording/dataset_loader.h"
#include "sim/recording/dataset_writer.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

Image SyntheticImage(int index) {
  Image img;
  img.stamp_s = 0.5 * index;
  img.intrinsics.width_px = 32;
  img.intrinsics.height_px = 24;
  img.intrinsics.fx_px = 30.5;
  img.intrinsics.fy_px = 31.25;
  img.intrinsics.cx_px = 15.5;
  img.intrinsics.cy_px = 11.5;
  img.intrinsics.k1 = -0.1;
  img.intrinsics.p2 = 0.001;
  img.T_base_camera = MakePose(0.2, 0.0, 0.5, 0.0, 0.1, 0.0) * T_body_optical();
  for (int i = 0; i < 32 * 24; ++i) {
    for (int c = 0; c < 3; ++c) img.rgb.push_back(static_cast<uint8_t>((i * 7 + c * 50 + index * 13) % 256));
    img.depth_m.push_back(i % 11 == 0 ? 0.0f : 0.5f + 0.0123f * i + index);
  }
  return img;
}

class DatasetTest : public ::testing::Test {
 protected:
  // The writers create the dataset folder themselves: it does not exist yet.
  test_support::ScopedTempDir tmp_;
  std::filesystem::path dir_ = tmp_ / "dataset";
};

TEST_F(DatasetTest, RoundTrip) {
  DatasetInfo info;
  info.scenario = "scenarios/x.yaml";
  info.world = "worlds/y.yaml";
  info.seed = 17;
  info.rate_hz = 2.0;
  std::vector<Isometry3> truth;
  {
    DatasetWriter writer(dir_, info);
    for (int i = 0; i < 3; ++i) {
      truth.push_back(MakePose(i, 2.0 * i, 0.1, 0.01 * i, 0.02, 0.3 * i));
      writer.Add(SyntheticImage(i), truth.back());
    }
    writer.Finish();
    EXPECT_EQ(writer.count(), 3);
  }
  // No temporary files left behind.
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir_)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
  const Dataset ds = LoadDataset(dir_);
  EXPECT_EQ(ds.info.seed, 17u);
  EXPECT_EQ(ds.info.world, "worlds/y.yaml");
  ASSERT_EQ(ds.frames.size(), 3u);
  const Image ref = SyntheticImage(0);
  EXPECT_EQ(ds.intrinsics.fx_px, ref.intrinsics.fx_px);
  EXPECT_EQ(ds.intrinsics.fy_px, ref.intrinsics.fy_px);
  EXPECT_EQ(ds.intrinsics.cx_px, ref.intrinsics.cx_px);
  EXPECT_EQ(ds.intrinsics.k1, ref.intrinsics.k1);
  EXPECT_EQ(ds.intrinsics.p2, ref.intrinsics.p2);
  EXPECT_TRUE(ds.T_base_camera.isApprox(ref.T_base_camera, 1e-12));
  for (int i = 0; i < 3; ++i) {
    const Image want = SyntheticImage(i);
    const Image got = LoadDatasetImage(ds, i);
    EXPECT_EQ(got.rgb, want.rgb);
    ASSERT_EQ(got.depth_m.size(), want.depth_m.size());
    for (std::size_t p = 0; p < want.depth_m.size(); ++p) ASSERT_NEAR(got.depth_m[p], want.depth_m[p], 0.0005 + 1e-6);  // millimetre rounding
    EXPECT_NEAR(ds.frames[i].stamp_s, want.stamp_s, 1e-6);
    const Isometry3 T_world_camera = truth[i] * want.T_base_camera;
    EXPECT_TRUE(ds.frames[i].T_world_camera.translation().isApprox(T_world_camera.translation(), 1e-6));
    EXPECT_TRUE(ds.frames[i].T_world_camera.linear().isApprox(T_world_camera.linear(), 1e-6));
  }
}

TEST_F(DatasetTest, MissingOrInconsistentFilesAreInputErrors) {
  EXPECT_THROW(LoadDataset(dir_), InputError);
  {
    DatasetWriter writer(dir_, DatasetInfo{});
    writer.Add(SyntheticImage(0), Isometry3::Identity());
    writer.Finish();
  }
  std::filesystem::remove(dir_ / "camera" / "calibration.yaml");
  EXPECT_THROW(LoadDataset(dir_), InputError);
}

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// One PLY per half-sweep of the pan/tilt unit: a held tilt whose encoder dithers by its noise is one sweep,
// and each change of LaserScan::sweep_index starts the next.
TEST_F(DatasetTest, SweepFilesFollowTheHalfSweepIndexNotTheEncoderNoise) {
  const auto scan = [](double tilt_rad, int sweep_index) {
    LaserScan s;
    s.tilt_rad = tilt_rad;
    s.sweep_index = sweep_index;
    s.angles_rad = {0.0f};
    s.ranges_m = {2.0f};
    s.max_range = {0};
    return s;
  };
  const ScanTruth truth;
  {
    SweepPlySink held(dir_ / "held");
    for (int k = 0; k < 200; ++k) held.OnLaserScan(scan(0.1 + ((k * 7919) % 5 - 2) * 2e-3, -1), truth);
    held.Finish();
    EXPECT_EQ(held.sweeps(), 1);
  }
  SweepPlySink swept(dir_ / "swept");
  for (int k = 0; k < 10; ++k) swept.OnLaserScan(scan(0.0, -1), truth);   // held before the sweep starts
  for (int index : {0, 1, 2}) {
    for (int k = 0; k < 10; ++k) swept.OnLaserScan(scan(0.01 * k, index), truth);
  }
  swept.Finish();
  EXPECT_EQ(swept.sweeps(), 4);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "swept" / "laser" / "sweeps" / "000003.ply"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "swept" / "laser" / "sweeps" / "000004.ply"));
}

// End to end through the real binary and the scenario runner: a short drive, twice with the same seed.
TEST_F(DatasetTest, SimlocDatasetIsDeterministicAndLoadsBack) {
  // tests/CMakeLists.txt builds the binary before this test: missing means broken, not skipped.
  ASSERT_TRUE(std::filesystem::exists(SIMLOC_BINARY)) << SIMLOC_BINARY;
  const std::string scenario = std::string(SIMLOC_DATA_DIR) + "/tests/data/scenarios/short_drive.yaml";
  auto run = [&](const std::filesystem::path& out, const std::string& threads) {
    const std::string cmd = "LP_NUM_THREADS=" + threads + " " + std::string(SIMLOC_BINARY) + " dataset " + scenario +
                            " --out " + out.string() + " --rate 5 --duration 1 --width 96 --height 72 >/dev/null 2>&1";
    return std::system(cmd.c_str());
  };
  ASSERT_EQ(run(dir_ / "a", "2"), 0);
  ASSERT_EQ(run(dir_ / "b", "1"), 0);  // another llvmpipe thread count must not change a byte
  const Dataset a = LoadDataset(dir_ / "a");
  ASSERT_EQ(a.frames.size(), 6u);  // t = 0, 0.2, ..., 1.0
  EXPECT_EQ(a.intrinsics.width_px, 96);
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    EXPECT_NEAR(a.frames[i].stamp_s, 0.2 * i, 1e-6);
    const Image img = LoadDatasetImage(a, i);
    EXPECT_EQ(img.rgb.size(), 96u * 72u * 3u);
    EXPECT_EQ(img.depth_m.size(), 96u * 72u);
    const std::string name = a.frames[i].rgb_file.filename().string();
    EXPECT_EQ(ReadFile(dir_ / "a" / "camera" / "rgb" / name), ReadFile(dir_ / "b" / "camera" / "rgb" / name)) << name;
    EXPECT_EQ(ReadFile(dir_ / "a" / "camera" / "depth" / name), ReadFile(dir_ / "b" / "camera" / "depth" / name)) << name;
  }
  EXPECT_EQ(ReadFile(dir_ / "a" / "camera" / "poses.tum"), ReadFile(dir_ / "b" / "camera" / "poses.tum"));
  // The robot drives forward: the camera moves.
  EXPECT_GT((a.frames.back().T_world_camera.translation() - a.frames.front().T_world_camera.translation()).norm(), 0.05);
  // The dataset is self-describing: the run's streams sit beside the images, with their rates in meta.yaml.
  for (const char* stream : {"groundtruth.tum", "odometry.tum", "imu.csv", "scans.bin"}) {
    EXPECT_FALSE(ReadFile(dir_ / "a" / stream).empty()) << stream;
    EXPECT_EQ(ReadFile(dir_ / "a" / stream), ReadFile(dir_ / "b" / stream)) << stream;
  }
  EXPECT_GT(a.info.sweeps, 0);
  EXPECT_FALSE(ReadFile(dir_ / "a" / "laser" / "sweeps" / "000000.ply").empty());
  EXPECT_DOUBLE_EQ(a.info.laser_rate_hz, 75.0);
  EXPECT_GT(a.info.imu_rate_hz, 0.0);
  EXPECT_GT(a.info.odometry_rate_hz, 0.0);
}

}  // namespace
}  // namespace simloc::sim
