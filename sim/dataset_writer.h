// Dataset writer: camera datasets on disk (format in docs/formats.md, "Images/Datasets"). Every file is written
// to a temporary name in the same folder and renamed when complete, so an interrupted run never leaves a
// half-written file under its final name.
//   DIR/camera/rgb/NNNNNN.png     8-bit RGB
//   DIR/camera/depth/NNNNNN.png   16-bit z-depth in millimetres (TUM RGB-D convention), 0 = no return
//   DIR/camera/poses.tum          "t x y z qx qy qz qw": T_world_camera (optical frame) at each image
//   DIR/camera/calibration.yaml   OpenCV FileStorage: camera_matrix, distortion_coefficients, size, T_base_camera
//   DIR/meta.yaml                 what produced it: scenario, world, seed, counts, rate
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "localizer/messages.h"
#include "sim/camera_sensor.h"
#include "sim/scenario_runner.h"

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
};

// Writes one image after another into DIR. Finish() closes poses.tum and writes meta.yaml.
class DatasetWriter {
 public:
  DatasetWriter(const std::filesystem::path& dir, const DatasetInfo& info);
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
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
  std::ofstream poses_;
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
