#include "localizer/common/pose.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace simloc {

Eigen::Matrix3d RotationFromRpy(const Rpy& rpy) {
  return (Eigen::AngleAxisd(rpy.yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Rpy RpyFromRotation(const Eigen::Matrix3d& R) {
  Rpy out;
  // Pitch from the clamped sine keeps asin defined when rounding pushes |R(2,0)| just past 1.
  const double s = std::clamp(-R(2, 0), -1.0, 1.0);
  out.pitch_rad = std::asin(s);
  if (std::abs(s) < 1.0 - 1e-12) {
    out.roll_rad = std::atan2(R(2, 1), R(2, 2));
    out.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  } else {
    // Gimbal lock: only yaw - roll (or yaw + roll) is observable; put it all in yaw.
    out.roll_rad = 0.0;
    out.yaw_rad = std::atan2(-R(0, 1), R(1, 1));
  }
  return out;
}

Isometry3 MakePose(const Eigen::Vector3d& t_m, const Rpy& rpy) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = RotationFromRpy(rpy);
  T.translation() = t_m;
  return T;
}

Isometry3 MakePose(double x_m, double y_m, double z_m, double roll_rad, double pitch_rad, double yaw_rad) {
  return MakePose(Eigen::Vector3d(x_m, y_m, z_m), Rpy{roll_rad, pitch_rad, yaw_rad});
}

double WrapAngle(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a - std::numbers::pi;
}

double DegToRad(double deg) { return deg * std::numbers::pi / 180.0; }
double RadToDeg(double rad) { return rad * 180.0 / std::numbers::pi; }

std::string TumLine(double stamp_s, const Isometry3& T_world_body) {
  Eigen::Quaterniond q(T_world_body.linear());
  q.normalize();
  // A canonical sign (qw >= 0) so that the same rotation always prints the same digits.
  if (q.w() < 0) q.coeffs() *= -1.0;
  const Eigen::Vector3d& t = T_world_body.translation();
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", stamp_s, t.x(), t.y(), t.z(), q.x(),
                q.y(), q.z(), q.w());
  return buf;
}

}  // namespace simloc
