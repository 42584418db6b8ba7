// Local image features for place recognition: SIFT (128-D float descriptors, the stand-in for the paper's
// SURF, which Debian's OpenCV lacks) or ORB (256-bit binary descriptors, the fast option). One keypoint keeps
// its pixel position, its dominant orientation (what the re-ranking's orientation histogram compares) and its
// scale; descriptors are one row per keypoint (CV_32F for SIFT, CV_8U 32 bytes for ORB).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "localizer/common/messages.h"

namespace simloc {

enum class FeatureType { kSift, kOrb };
const char* FeatureTypeName(FeatureType type);  // "sift", "orb"
// Throws InputError(key "features") for any other name.
FeatureType ParseFeatureType(const std::string& name);

struct FeatureParams {
  FeatureType type = FeatureType::kSift;
  int max_features = 1000;  // SIFT: nfeatures (strongest kept); ORB: nfeatures
  // The detector runs on the grey image resized by this factor (area interpolation); keypoints are mapped back
  // to full-resolution pixels (pt, size), so depth look-ups and the relative pose are unchanged. OpenCV's SIFT
  // doubles its input first (first octave -1, fixed in 4.6), so 0.5 makes it work on the camera's own
  // resolution: about 4x fewer pixels (docs/place_recognition.md, "Speed"). Stored in the database file.
  double image_scale = 1.0;  // (0.1, 1]
  // Local contrast equalisation (CLAHE, clip 2, 8 x 8 tiles) of the grey image before detection, so a dimly lit
  // query gives features that SIFT's absolute contrast threshold would drop. Stored in the database file.
  bool equalize = false;
  void ValidateOrThrow() const;
};

struct ImageFeatures {
  std::vector<cv::KeyPoint> keypoints;  // pt [px], angle [deg, 0..360), size [px]
  cv::Mat descriptors;                  // one row per keypoint
};

// The grey image of an RGB message (rgb.size() must be width * height * 3).
cv::Mat GreyFromImage(const Image& image);
ImageFeatures ExtractFeatures(const cv::Mat& grey, const FeatureParams& params);

}  // namespace simloc
