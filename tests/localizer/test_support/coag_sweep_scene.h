// Test helper for the COAG tests: hand-built tilt sweeps of a scene of axis-aligned boxes in the level frame,
// from a base that may roll, pitch and drive during the sweep, with the scans and context exactly as
// MclLocalizer hands them to a model (T_base_laser moved into the update's base frame).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <vector>

#include "localizer/common/messages.h"
#include "localizer/filter/measurement_model.h"
#include "tests/localizer/test_support/map_test_util.h"

namespace simloc::coag_test {

struct Box {
  double lo[3], hi[3];
};

struct SweepSpec {
  std::vector<Box> boxes;        // the scene in the update's level frame
  double roll_rad = 0.0, pitch_rad = 0.0;  // base attitude (the same at every scan)
  double drive_m = 0.0;          // the base moves this far along x during the sweep, ending at the origin
  double laser_height_m = 0.5;   // laser origin above the base origin
  double tilt_from_deg = 0.0, tilt_to_deg = -45.0, tilt_step_deg = 1.0;  // negative = up
  std::vector<double> beam_angles_deg = {0.0};
  double max_range_m = 30.0;
  bool give_attitude = true;     // false: the context carries no attitude
};

inline Eigen::Matrix3d RollPitch(double roll, double pitch) {
  return (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

struct Sweep {
  std::vector<LaserScan> scans;
  UpdateContext context;
};

inline Sweep MakeSweep(const SweepSpec& spec) {
  Sweep out;
  const int n = static_cast<int>(std::round(std::abs(spec.tilt_to_deg - spec.tilt_from_deg) / spec.tilt_step_deg)) + 1;
  const double dir = spec.tilt_to_deg < spec.tilt_from_deg ? -1.0 : 1.0;
  const Eigen::Matrix3d R = RollPitch(spec.roll_rad, spec.pitch_rad);
  out.context.attitude_valid = spec.give_attitude;
  out.context.roll_rad = spec.roll_rad;
  out.context.pitch_rad = spec.pitch_rad;
  for (int s = 0; s < n; ++s) {
    const double tilt = (spec.tilt_from_deg + dir * s * spec.tilt_step_deg) * M_PI / 180.0;
    Eigen::Isometry3d T_update_scan = Eigen::Isometry3d::Identity();
    T_update_scan.translation().x() = n > 1 ? -spec.drive_m * (1.0 - double(s) / (n - 1)) : 0.0;
    Eigen::Isometry3d T_basethen_laser = Eigen::Isometry3d::Identity();
    T_basethen_laser.translation() = Eigen::Vector3d(0, 0, spec.laser_height_m);
    T_basethen_laser.linear() = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
    Eigen::Isometry3d T_levelthen_basethen = Eigen::Isometry3d::Identity();
    T_levelthen_basethen.linear() = R;
    const Eigen::Isometry3d T_level_laser = T_update_scan * T_levelthen_basethen * T_basethen_laser;
    LaserScan scan;
    scan.stamp_s = 0.01 * s;
    scan.max_range_m = spec.max_range_m;
    scan.tilt_rad = tilt;
    scan.sweep_index = 0;
    scan.T_base_laser = T_update_scan * T_basethen_laser;
    for (double a_deg : spec.beam_angles_deg) {
      const double a = a_deg * M_PI / 180.0;
      const Eigen::Vector3d d = T_level_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      double best = std::numeric_limits<double>::infinity();
      for (const Box& b : spec.boxes)
        if (auto t = map_test::RayBoxEntry(T_level_laser.translation(), d, b.lo, b.hi, spec.max_range_m))
          best = std::min(best, *t);
      scan.angles_rad.push_back(static_cast<float>(a));
      const bool hit = std::isfinite(best);
      scan.ranges_m.push_back(static_cast<float>(hit ? best : spec.max_range_m));
      scan.max_range.push_back(hit ? 0 : 1);
    }
    out.scans.push_back(scan);
    out.context.scans.push_back({T_update_scan, spec.give_attitude, spec.roll_rad, spec.pitch_rad});
  }
  return out;
}

}  // namespace simloc::coag_test
