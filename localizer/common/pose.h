// Pose math shared by every module: REP-103 frames (x forward, y left, z up), roll-pitch-yaw about fixed
// X-Y-Z axes (R = Rz(yaw) * Ry(pitch) * Rx(roll)), and TUM trajectory lines. Transforms are named T_a_b: the
// pose of frame b expressed in frame a.
#pragma once

#include <Eigen/Geometry>
#include <iosfwd>
#include <string>

namespace simloc {

using Isometry3 = Eigen::Isometry3d;

struct Rpy {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

Eigen::Matrix3d RotationFromRpy(const Rpy& rpy);
Rpy RpyFromRotation(const Eigen::Matrix3d& R);
Isometry3 MakePose(double x_m, double y_m, double z_m, double roll_rad, double pitch_rad, double yaw_rad);
Isometry3 MakePose(const Eigen::Vector3d& t_m, const Rpy& rpy);

// Wraps an angle to [-pi, pi).
double WrapAngle(double angle_rad);
double DegToRad(double deg);
double RadToDeg(double rad);

// One TUM line "t x y z qx qy qz qw" with fixed precision, so equal inputs give byte-identical files.
std::string TumLine(double stamp_s, const Isometry3& T_world_body);

}  // namespace simloc
