// Dataset loader: reads a camera dataset written by sim/recording/dataset_writer.h (docs/formats.md, "Images/Datasets")
// back into plain structs and simloc::Image, e.g. for image-database building and offline tests.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "localizer/common/messages.h"
#include "sim/recording/dataset_writer.h"

namespace simloc::sim {

struct DatasetFrame {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();  // optical frame
  std::filesystem::path rgb_file;
  std::filesystem::path depth_file;  // empty when the frame has no depth
};

struct Dataset {
  std::filesystem::path dir;
  DatasetInfo info;
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  std::vector<DatasetFrame> frames;
};

// Throws InputError naming the file (and line for poses.tum / meta.yaml) when something is missing or malformed.
Dataset LoadDataset(const std::filesystem::path& dir);
// The frame's RGB (and depth in metres when present), with the dataset's intrinsics and mount.
Image LoadDatasetImage(const Dataset& dataset, std::size_t index);

}  // namespace simloc::sim
