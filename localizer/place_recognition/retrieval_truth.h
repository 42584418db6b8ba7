// Ground truth for place retrieval: which database images a query image should retrieve. Two kinds:
// pose-based (the database camera within max_distance_m and max_heading_rad of the query camera; heading is the
// yaw of the optical axis in the world) and co-visibility (the share of the query's depth pixels, sampled on a
// grid, that reproject into the database image and land on a database depth within a tolerance: the two
// images see the same surfaces).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "localizer/common/messages.h"

namespace simloc {

// Yaw of the optical axis (camera z) in the world x-y plane [rad].
double OpticalHeading(const Eigen::Isometry3d& T_world_camera);

bool WithinPose(const Eigen::Isometry3d& T_world_query, const Eigen::Isometry3d& T_world_db, double max_distance_m,
                double max_heading_rad);

struct CovisibilityParams {
  int stride_px = 16;              // query depth sampled every stride_px pixels
  double depth_tolerance_m = 0.1;  // plus 2 % of the depth
  double min_share = 0.3;          // co-visible when at least this share of the query's samples agree
};

// Sampled 3-D points of an image with depth, in the world frame (empty without depth).
std::vector<Eigen::Vector3d> SampleWorldPoints(const Image& image, const Eigen::Isometry3d& T_world_camera, int stride_px);

// Share of `points_world` that project into `db` (pinhole, distortion ignored) with a db depth that agrees.
double CovisibleShare(const std::vector<Eigen::Vector3d>& points_world, const Image& db,
                      const Eigen::Isometry3d& T_world_db_camera, const CovisibilityParams& params);

}  // namespace simloc
