// Relative pose of a query camera to a database camera from matched keypoints (Sec. III-F of the coarse-to-fine
// paper): the essential matrix of the calibrated camera (cv::findEssentialMat with RANSAC, cv::recoverPose)
// gives the rotation and the direction of the translation, without scale; the database image's depth at its
// keypoints makes them 3-D points, so PnP with RANSAC (cv::solvePnPRansac) gives the metric pose. Both are
// reported so they can be compared (the angle between their translation directions and rotations).
// Frames: optical camera frames (z forward, x right, y down); T_db_query is the query camera in the database
// camera's frame.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "localizer/common/messages.h"

namespace simloc {

struct RelativePoseParams {
  double ransac_threshold_px = 1.5;  // essential matrix: Sampson distance [px]
  double confidence = 0.999;
  int min_essential_inliers = 10;
  double pnp_reprojection_px = 4.0;  // PnP inlier threshold [px]
  int pnp_iterations = 300;
  int min_pnp_inliers = 8;
  void ValidateOrThrow() const;
};

struct RelativePose {
  bool essential_ok = false;
  int essential_inliers = 0;
  Eigen::Matrix3d R_db_query = Eigen::Matrix3d::Identity();           // from the essential matrix
  Eigen::Vector3d direction_db_query = Eigen::Vector3d::Zero();       // unit: query camera centre in the db frame

  bool pnp_ok = false;
  int pnp_inliers = 0;
  Eigen::Isometry3d T_db_query = Eigen::Isometry3d::Identity();       // metric, from PnP

  // When both are ok: the angle between the two translation directions and between the two rotations [rad].
  double direction_disagreement_rad = -1.0;
  double rotation_disagreement_rad = -1.0;
};

// query_px[k] and db_px[k] are one match (distorted pixels, both taken with `intrinsics`); db_depth_m[k] is the
// database image's z-depth at db_px[k] (<= 0: none, the match is not used for PnP). Sizes must agree.
RelativePose EstimateRelativePose(const std::vector<cv::Point2f>& query_px, const std::vector<cv::Point2f>& db_px,
                                  const std::vector<float>& db_depth_m, const CameraIntrinsics& intrinsics,
                                  const RelativePoseParams& params);

// Undistorted normalised image coordinates (x/z, y/z) of distorted pixels.
std::vector<cv::Point2f> NormalizedPoints(const std::vector<cv::Point2f>& px, const CameraIntrinsics& intrinsics);

}  // namespace simloc
