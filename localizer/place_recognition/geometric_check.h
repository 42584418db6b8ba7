// Geometric consistency of the matches between a query and a database image (the coarse-to-fine paper, Sec.
// III-E): descriptor matches (nearest neighbour with Lowe's ratio test), then the histogram of the keypoints'
// orientation differences; the matches near its peak are the inliers, the rest (which disagree with the
// dominant image rotation) are removed. The inlier count re-ranks the retrieved images.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "localizer/place_recognition/features.h"

namespace simloc {

struct MatchParams {
  double ratio = 0.8;  // keep a match when best distance < ratio * second best
  void ValidateOrThrow() const;
};

struct OrientationCheckParams {
  int bins = 36;               // of the 360 deg of orientation difference
  double tolerance_deg = 15;   // inliers: within this of the peak's mean difference
  void ValidateOrThrow() const;
};

// query -> database matches (DMatch::queryIdx into `query`, trainIdx into `database`), one per query row at
// most. Both must have the descriptor type of `type`.
std::vector<cv::DMatch> MatchDescriptors(const cv::Mat& query, const cv::Mat& database, FeatureType type,
                                         const MatchParams& params);

struct OrientationCheck {
  std::vector<cv::DMatch> inliers;
  double dominant_rotation_deg = 0.0;  // mean query-minus-database orientation of the peak bin, in [0, 360)
};
// The matches whose orientation difference agrees with the dominant one; empty for no matches.
OrientationCheck CheckOrientations(const std::vector<cv::KeyPoint>& query, const std::vector<cv::KeyPoint>& database,
                                   const std::vector<cv::DMatch>& matches, const OrientationCheckParams& params);

}  // namespace simloc
