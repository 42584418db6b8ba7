// Encoder quantisation and planar dead reckoning of the skid-steer wheel odometry.
#include "sim/sensors/wheel_odometry.h"

#include <cmath>
#include <numbers>

#include "localizer/common/pose.h"

namespace simloc::sim {

WheelOdometry::WheelOdometry(const OdometryParams& params, const WheelParams& wheels, uint64_t seed)
    : params_(params), wheels_(wheels), rng_(seed) {}

Odometry WheelOdometry::Update(double stamp_s, const std::array<double, 4>& wheel_angles_rad) {
  const double ticks_per_rad = params_.encoder_ticks_per_rev / (2.0 * std::numbers::pi);
  std::array<int64_t, 4> ticks{};
  for (int w = 0; w < 4; ++w) ticks[w] = static_cast<int64_t>(std::floor(wheel_angles_rad[w] * ticks_per_rad));

  double v_mps = 0.0, omega_rps = 0.0;
  if (last_ticks_) {
    // Tick noise: the count read over an interval is off by a Gaussian number of (fractional) ticks, which
    // models encoder edge jitter and backlash; it does not accumulate into the stored count.
    std::array<double, 4> delta_ticks{};
    for (int w = 0; w < 4; ++w) {
      delta_ticks[w] = static_cast<double>(ticks[w] - (*last_ticks_)[w]) + params_.noise_per_tick * unit_normal_(rng_);
    }
    const double metres_per_tick = 1.0 / ticks_per_rad * wheels_.radius_m;
    const double left_m = 0.5 * (delta_ticks[0] + delta_ticks[2]) * metres_per_tick * (1.0 + params_.scale_error_left);
    const double right_m =
        0.5 * (delta_ticks[1] + delta_ticks[3]) * metres_per_tick * (1.0 + params_.scale_error_right);
    const double track_m = wheels_.track_m * (1.0 + params_.track_error);
    const double d_m = 0.5 * (left_m + right_m);
    const double dyaw_rad = (right_m - left_m) / track_m;
    // Midpoint heading: exact for constant curvature to second order.
    const double mid_yaw = yaw_rad_ + 0.5 * dyaw_rad;
    x_m_ += d_m * std::cos(mid_yaw);
    y_m_ += d_m * std::sin(mid_yaw);
    yaw_rad_ = WrapAngle(yaw_rad_ + dyaw_rad);
    const double dt_s = stamp_s - *last_stamp_s_;
    if (dt_s > 0) {
      v_mps = d_m / dt_s;
      omega_rps = dyaw_rad / dt_s;
    }
  }
  last_ticks_ = ticks;
  last_stamp_s_ = stamp_s;

  Odometry odo;
  odo.stamp_s = stamp_s;
  odo.T_odom_base = MakePose(x_m_, y_m_, 0.0, 0.0, 0.0, yaw_rad_);
  odo.v_mps = v_mps;
  odo.omega_rps = omega_rps;
  return odo;
}

}  // namespace simloc::sim
