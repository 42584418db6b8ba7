// RunSink: what a scenario run hands to everything that listens to it (the recorder, datasets, the closed-loop
// evaluation), in time order, as plain messages plus the ground truth they need. Its own header so that
// listeners depend on this seam and not on the runner that drives it.
#pragma once

#include <Eigen/Geometry>

#include "localizer/common/messages.h"

namespace simloc::sim {

// Ground truth of the laser at a scan, for sinks that need it (the point cloud is built from it).
struct ScanTruth {
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_base_laser = Eigen::Isometry3d::Identity();  // at the true joint angles
};

// Receives everything the run produces, in time order. Default methods ignore the message.
class RunSink {
 public:
  virtual ~RunSink() = default;
  virtual void OnGroundTruth(double /*stamp_s*/, const Eigen::Isometry3d& /*T_world_base*/) {}
  virtual void OnLaserScan(const LaserScan& /*scan*/, const ScanTruth& /*truth*/) {}
  virtual void OnImu(const Imu& /*imu*/) {}
  // T_world_odom: the odometry frame (the settled start pose, planar) in the world, for plotting.
  virtual void OnOdometry(const Odometry& /*odometry*/, const Eigen::Isometry3d& /*T_world_odom*/) {}
  virtual void OnEstimate(const PoseEstimate& /*estimate*/) {}
  // T_world_camera: the TRUE optical-frame pose the image was rendered from (image.T_base_camera is the mount
  // at the unit's true joint angles, so T_world_camera = T_world_base(truth) * image.T_base_camera).
  virtual void OnImage(const Image& /*image*/, const Eigen::Isometry3d& /*T_world_camera*/) {}
};

}  // namespace simloc::sim
