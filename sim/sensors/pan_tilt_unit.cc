// Trapezoidal joint motion for the pan/tilt unit and its encoder model.
#include "sim/sensors/pan_tilt_unit.h"

#include <algorithm>
#include <cmath>

namespace simloc::sim {
namespace {

// One step of a rate- and acceleration-limited move towards target_rad. The desired speed is the largest one
// from which the axis can still brake to rest at the target, solved for the discrete step (the position after
// this step plus the braking distance v^2 / 2a must not pass the target), so the profile is trapezoidal (or
// triangular for short moves) without overshoot. Returns true when the axis arrived and is at rest this step.
bool StepAxis(double target_rad, double max_rate_rps, double max_accel_rps2, double dt_s, double& pos_rad,
              double& rate_rps) {
  const double d = target_rad - pos_rad;
  const double dv_max = max_accel_rps2 * dt_s;
  // Within one step's worth of the smallest motion (a dt^2, 7e-5 rad at 240 Hz, below the encoder resolution) and
  // slow: stop on the target. Without this the discrete braking can dither around it forever.
  if (std::abs(d) <= dv_max * dt_s + 1e-12 && std::abs(rate_rps) <= 2.0 * dv_max) {
    pos_rad = target_rad;
    rate_rps = 0.0;
    return true;
  }
  // Work in the direction of the target: distance dist > 0, speed v towards it.
  const double dir = d > 0 ? 1.0 : -1.0;
  const double dist = std::abs(d);
  const double v = dir * rate_rps;
  const double a = max_accel_rps2;
  // v_new^2 / (2a) + (v + v_new) dt / 2 = dist  ->  the largest v_new that still stops on the target.
  const double half = 0.5 * a * dt_s;
  const double radicand = half * half + 2.0 * a * dist - a * v * dt_s;
  const double v_stop = radicand > 0 ? -half + std::sqrt(radicand) : -max_rate_rps;
  const double v_desired = std::min(max_rate_rps, v_stop);
  const double v_new = v + std::clamp(v_desired - v, -dv_max, dv_max);
  const double pos_new = pos_rad + dir * 0.5 * (v + v_new) * dt_s;
  // Reaching or crossing the target within this step at (near) rest: stop on it.
  if ((target_rad - pos_new) * d <= 1e-12 && std::abs(v_new) <= 2.0 * dv_max + 1e-12) {
    pos_rad = target_rad;
    rate_rps = 0.0;
    return true;
  }
  pos_rad = pos_new;
  rate_rps = dir * v_new;
  return false;
}

}  // namespace

Eigen::Isometry3d LaserPoseInBase(const PanTiltParams& params, double tilt_rad, double pan_rad) {
  const Eigen::Isometry3d joint(Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()));
  return params.T_base_pantilt * joint * params.T_pantilt_laser;
}

PanTiltUnit::PanTiltUnit(const PanTiltParams& params, uint64_t seed, double initial_tilt_rad,
                         double initial_pan_rad)
    : params_(params), rng_(seed) {
  state_.tilt_rad = std::clamp(initial_tilt_rad, params_.tilt_min_rad, params_.tilt_max_rad);
  state_.pan_rad = std::clamp(initial_pan_rad, params_.pan_min_rad, params_.pan_max_rad);
  tilt_target_rad_ = state_.tilt_rad;
  pan_target_rad_ = state_.pan_rad;
  tilt_rate_limit_rps_ = params_.max_rate_rps;
}

void PanTiltUnit::CommandTilt(double tilt_rad, uint64_t request_id) {
  sweeping_ = false;
  request_id_ = request_id;
  tilt_target_rad_ = std::clamp(tilt_rad, params_.tilt_min_rad, params_.tilt_max_rad);
  tilt_rate_limit_rps_ = params_.max_rate_rps;
}

void PanTiltUnit::CommandPan(double pan_rad) {
  pan_target_rad_ = std::clamp(pan_rad, params_.pan_min_rad, params_.pan_max_rad);
}

void PanTiltUnit::CommandTiltSweep(double from_rad, double to_rad, double rate_rps, int passes,
                                   uint64_t request_id) {
  sweeping_ = true;
  request_id_ = request_id;
  ++half_sweep_;
  sweep_from_rad_ = std::clamp(from_rad, params_.tilt_min_rad, params_.tilt_max_rad);
  sweep_to_rad_ = std::clamp(to_rad, params_.tilt_min_rad, params_.tilt_max_rad);
  tilt_rate_limit_rps_ = std::clamp(std::abs(rate_rps), 1e-6, params_.max_rate_rps);
  tilt_target_rad_ = sweep_to_rad_;
  passes_wanted_ = passes;
  passes_done_ = 0;
  if (passes_wanted_ == 0) sweeping_ = false;
}

bool PanTiltUnit::tilt_settled() const {
  return !sweeping_ && state_.tilt_rad == tilt_target_rad_ && state_.tilt_rate_rps == 0.0;
}

void PanTiltUnit::Step(double dt_s) {
  const bool arrived = StepAxis(tilt_target_rad_, tilt_rate_limit_rps_, params_.max_accel_rps2, dt_s,
                                state_.tilt_rad, state_.tilt_rate_rps);
  StepAxis(pan_target_rad_, params_.max_rate_rps, params_.max_accel_rps2, dt_s, state_.pan_rad,
           state_.pan_rate_rps);
  if (sweeping_ && arrived) {
    ++passes_done_;
    if (passes_wanted_ >= 0 && passes_done_ >= passes_wanted_) {
      sweeping_ = false;
    } else {
      // A degenerate sweep (from == to) would count a pass every step; that is harmless and bounded.
      tilt_target_rad_ = (tilt_target_rad_ == sweep_to_rad_) ? sweep_from_rad_ : sweep_to_rad_;
      ++half_sweep_;
    }
  }
}

double PanTiltUnit::ReadEncoder(double angle_rad) {
  const double jittered = angle_rad + params_.encoder_noise_rad * unit_normal_(rng_);
  const double res = params_.encoder_resolution_rad;
  if (res <= 0.0) return jittered;
  return std::round(jittered / res) * res;
}

double PanTiltUnit::ReadTiltEncoder() { return ReadEncoder(state_.tilt_rad); }
double PanTiltUnit::ReadPanEncoder() { return ReadEncoder(state_.pan_rad); }

}  // namespace simloc::sim
