// WheelOdometry: dead reckoning from the four wheel encoders of the skid-steer robot, as the Pioneer's
// controller does it. Wheel angles are quantised to encoder ticks with Gaussian tick noise; each side's
// travel uses the nominal wheel radius times (1 + that side's scale error) and the heading change uses the
// nominal track times (1 + track error). Slip and skid come from the physics itself (the wheels turn more
// than the chassis moves when it turns), so odometry drifts the way a real skid-steer robot's does.
// The odometry frame is the start pose: T_odom_base starts at identity; z, roll and pitch stay zero.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>

#include "localizer/common/messages.h"
#include "sim/robot/robot_description.h"

namespace simloc::sim {

class WheelOdometry {
 public:
  WheelOdometry(const OdometryParams& params, const WheelParams& wheels, uint64_t seed);

  // wheel_angles_rad: cumulative angles [0 FL, 1 FR, 2 RL, 3 RR]. The first call only latches the encoders.
  Odometry Update(double stamp_s, const std::array<double, 4>& wheel_angles_rad);

  double x_m() const { return x_m_; }
  double y_m() const { return y_m_; }
  double yaw_rad() const { return yaw_rad_; }

 private:
  OdometryParams params_;
  WheelParams wheels_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  std::optional<std::array<int64_t, 4>> last_ticks_;
  std::optional<double> last_stamp_s_;
  double x_m_ = 0.0, y_m_ = 0.0, yaw_rad_ = 0.0;
};

}  // namespace simloc::sim
