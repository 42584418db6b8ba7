// Dataset writer: camera datasets on disk (format in docs/formats.md, "Images/Datasets"). Every file is written
// to a temporary name in the same folder and renamed when complete, so an interrupted run never leaves a
// half-written file under its final name.
//   DIR/camera/rgb/NNNNNN.png     8-bit RGB
//   DIR/camera/depth/NNNNNN.png   16-bit z-depth in millimetres (TUM RGB-D convention), 0 = no return
//   DIR/camera/poses.tum          "t x y z qx qy qz qw": T_world_camera (optical frame) at each image
//   DIR/camera/calibration.yaml   OpenCV FileStorage: camera_matrix, distortion_coefficients, size, T_base_camera
//   DIR/laser/sweeps/NNNNNN.ply   the points of one tilt sweep, world frame from ground truth
//   DIR/meta.yaml                 what produced it: scenario, world, seed, counts, rates, frames, extrinsics
// `simloc dataset` also writes the run's own files into DIR (sim/recording/recorder.h): groundtruth.tum,
// odometry.tum, imu.csv, scans.bin and points.ply.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "localizer/common/atomic_file.h"
#include "localizer/common/messages.h"
#include "sim/scenario/run_sink.h"
#include "sim/sensors/camera_sensor.h"

namespace simloc::sim {

// Throws InputError(path, 0, "--out", ...) when the file cannot be written.
void WriteRgbPng(const std::filesystem::path& path, int width_px, int height_px, const std::vector<uint8_t>& rgb);
// Depth in metres -> 16-bit millimetres; 0 stays 0, beyond 65.535 m is written as 0 (no valid return).
void WriteDepthPng(const std::filesystem::path& path, int width_px, int height_px, const std::vector<float>& depth_m);
void WriteCalibrationYaml(const std::filesystem::path& path, const CameraIntrinsics& intrinsics,
                          const Eigen::Isometry3d& T_base_camera);

struct DatasetInfo {
  std::string scenario;
  std::string world;
  uint64_t seed = 0;
  double rate_hz = 0.0;
  // The sensor block of meta.yaml (rates, frames, extrinsics T_base_<sensor>, versions), already as YAML text
  // indented by two spaces under `sensors:`; empty for camera-only datasets.
  std::string sensors_yaml;
  int sweeps = 0;  // laser/sweeps/*.ply written
  // Read back from meta.yaml's sensors block by the loader (0 when absent).
  double laser_rate_hz = 0.0, imu_rate_hz = 0.0, odometry_rate_hz = 0.0;
};

// Splits the scans into tilt sweeps (a sweep ends where the scan's half-sweep index changes, so each end-to-end
// pass of the tilt is one sweep, and the scans while the tilt holds still form one) and writes each sweep's
// returns, in the world frame from ground truth, as DIR/laser/sweeps/NNNNNN.ply (binary little-endian, float
// x y z), each through a temporary name. A laser that never tilts gives one sweep for the whole run.
class SweepPlySink final : public RunSink {
 public:
  explicit SweepPlySink(const std::filesystem::path& dir);
  void OnLaserScan(const LaserScan& scan, const ScanTruth& truth) override;
  void Finish();  // writes the last, unfinished sweep
  int sweeps() const { return count_; }

 private:
  void Flush();
  std::filesystem::path dir_;
  std::vector<Eigen::Vector3f> points_world_m_;
  int last_sweep_index_ = -1;
  bool have_index_ = false;
  int count_ = 0;
};

// Writes one image after another into DIR. Finish() closes poses.tum and writes meta.yaml.
class DatasetWriter {
 public:
  DatasetWriter(const std::filesystem::path& dir, const DatasetInfo& info);
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  void SetSweeps(int sweeps) { info_.sweeps = sweeps; }
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  // T_world_base: ground truth at image.stamp_s.
  void Add(const Image& image, const Eigen::Isometry3d& T_world_base);
  // The same with the optical frame's true pose given directly (what RunSink::OnImage receives).
  void AddWithCameraPose(const Image& image, const Eigen::Isometry3d& T_world_camera);
  void Finish();
  int count() const { return count_; }

 private:
  std::filesystem::path dir_;
  DatasetInfo info_;
  std::unique_ptr<AtomicFile> poses_;  // camera/poses.tum, committed by Finish()
  int count_ = 0;
  bool calibration_written_ = false;
  bool finished_ = false;
};

// A RunSink that writes every camera image of a scenario run (the runner renders them at the camera's rate_hz
// from the true pose, the mount following the pan/tilt unit's true angles when the camera sits on it).
class CameraDatasetSink : public RunSink {
 public:
  explicit CameraDatasetSink(DatasetWriter& writer) : writer_(writer) {}
  void OnImage(const Image& image, const Eigen::Isometry3d& T_world_camera) override;

 private:
  DatasetWriter& writer_;
};

}  // namespace simloc::sim
