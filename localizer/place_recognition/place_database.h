// PlaceDatabase: the image database of coarse place recognition: the vocabulary, and per database image its
// true camera pose, keypoints, descriptors, words and the depth at each keypoint (for the metric relative pose),
// plus the inverted index over the words (rebuilt on load, it is a function of the words). Built from RGB-D
// images with known poses (PlaceDatabaseBuilder); saved and loaded as one versioned binary file
// (docs/formats.md, "Place database files") with a magic number, a version and a CRC-32, written atomically.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "localizer/common/messages.h"
#include "localizer/place_recognition/features.h"
#include "localizer/place_recognition/inverted_index.h"
#include "localizer/place_recognition/vocabulary.h"

namespace simloc {

struct PlaceDatabaseParams {
  FeatureParams features;
  VocabularyParams vocabulary;
  void ValidateOrThrow() const;
};

struct PlaceImage {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();  // optical frame
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::vector<float> depth_m;  // z-depth at each keypoint (nearest pixel); 0: none
  std::vector<int> words;      // one per keypoint
};

struct PlaceDatabase {
  PlaceDatabaseParams params;
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  std::unique_ptr<Vocabulary> vocabulary;
  std::vector<PlaceImage> images;
  std::unique_ptr<InvertedIndex> index;  // over images[j].words
};

class PlaceDatabaseBuilder {
 public:
  explicit PlaceDatabaseBuilder(const PlaceDatabaseParams& params);
  // Extracts the image's features and samples its depth (when given) at them. All images must share one
  // intrinsics and T_base_camera (std::invalid_argument otherwise).
  void Add(const Image& image, const Eigen::Isometry3d& T_world_camera);
  // Trains the vocabulary on all descriptors, assigns words and builds the index. Throws std::invalid_argument
  // when no image had features.
  PlaceDatabase Finish();
  int size() const { return static_cast<int>(images_.size()); }

 private:
  PlaceDatabaseParams params_;
  std::optional<CameraIntrinsics> intrinsics_;
  Eigen::Isometry3d T_base_camera_ = Eigen::Isometry3d::Identity();
  std::vector<PlaceImage> images_;
};

// Rebuilds db.index from the images' words.
void RebuildIndex(PlaceDatabase& db);

// Writes `db` atomically to `path`; InputError(path, 0, key, ...) when the file cannot be written.
void SavePlaceDatabase(const PlaceDatabase& db, const std::filesystem::path& path, const std::string& key = "");
// Throws InputError(path, 0, key, reason) for a missing, truncated, foreign, newer-version or corrupted file.
PlaceDatabase LoadPlaceDatabase(const std::filesystem::path& path, const std::string& key = "");

}  // namespace simloc
