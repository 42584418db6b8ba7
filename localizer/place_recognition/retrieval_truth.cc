// Retrieval ground truth.
#include "localizer/place_recognition/retrieval_truth.h"

#include <cmath>
#include <numbers>

namespace simloc {

double OpticalHeading(const Eigen::Isometry3d& T_world_camera) {
  const Eigen::Vector3d z = T_world_camera.linear().col(2);
  return std::atan2(z.y(), z.x());
}

bool WithinPose(const Eigen::Isometry3d& T_world_query, const Eigen::Isometry3d& T_world_db, double max_distance_m,
                double max_heading_rad) {
  const double d = (T_world_query.translation() - T_world_db.translation()).head<2>().norm();
  const double h = std::abs(std::remainder(OpticalHeading(T_world_query) - OpticalHeading(T_world_db), 2 * std::numbers::pi));
  return d <= max_distance_m && h <= max_heading_rad;
}

std::vector<Eigen::Vector3d> SampleWorldPoints(const Image& image, const Eigen::Isometry3d& T_world_camera, int stride_px) {
  std::vector<Eigen::Vector3d> out;
  const CameraIntrinsics& k = image.intrinsics;
  if (image.depth_m.size() != static_cast<std::size_t>(k.width_px) * k.height_px) return out;
  for (int r = stride_px / 2; r < k.height_px; r += stride_px)
    for (int c = stride_px / 2; c < k.width_px; c += stride_px) {
      const float z = image.depth_m[static_cast<std::size_t>(r) * k.width_px + c];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      const Eigen::Vector3d p((c - k.cx_px) / k.fx_px * z, (r - k.cy_px) / k.fy_px * z, z);
      out.push_back(T_world_camera * p);
    }
  return out;
}

double CovisibleShare(const std::vector<Eigen::Vector3d>& points_world, const Image& db,
                      const Eigen::Isometry3d& T_world_db_camera, const CovisibilityParams& params) {
  if (points_world.empty()) return 0.0;
  const CameraIntrinsics& k = db.intrinsics;
  if (db.depth_m.size() != static_cast<std::size_t>(k.width_px) * k.height_px) return 0.0;
  const Eigen::Isometry3d T_cam_world = T_world_db_camera.inverse();
  int agree = 0;
  for (const Eigen::Vector3d& pw : points_world) {
    const Eigen::Vector3d p = T_cam_world * pw;
    if (p.z() <= 0.05) continue;
    const long c = std::lround(k.fx_px * p.x() / p.z() + k.cx_px), r = std::lround(k.fy_px * p.y() / p.z() + k.cy_px);
    if (c < 0 || r < 0 || c >= k.width_px || r >= k.height_px) continue;
    const float z = db.depth_m[static_cast<std::size_t>(r) * k.width_px + c];
    if (z > 0.0f && std::abs(z - p.z()) <= params.depth_tolerance_m + 0.02 * p.z()) ++agree;
  }
  return static_cast<double>(agree) / static_cast<double>(points_world.size());
}

}  // namespace simloc
