// PanTiltUnit: the simulated pan/tilt actuator that carries the laser. Each axis moves with a trapezoidal
// profile (rate and acceleration limited) inside its joint limits, towards a commanded angle or back and forth
// between two tilt angles (a continuous or a counted sweep). Encoder readback is quantised to the encoder
// resolution, with Gaussian jitter from the unit's own seeded generator. Positive tilt pitches the beam plane
// down (REP-103 pitch about the unit's y axis), positive pan turns left.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>

#include "sim/robot/robot_description.h"

namespace simloc::sim {

// Laser pose in the base frame for the given joint angles: T_base_pantilt * Rz(pan) * Ry(tilt) * T_pantilt_laser.
Eigen::Isometry3d LaserPoseInBase(const PanTiltParams& params, double tilt_rad, double pan_rad);

struct PanTiltState {
  double tilt_rad = 0.0;
  double pan_rad = 0.0;
  double tilt_rate_rps = 0.0;
  double pan_rate_rps = 0.0;
};

class PanTiltUnit {
 public:
  PanTiltUnit(const PanTiltParams& params, uint64_t seed, double initial_tilt_rad = 0.0,
              double initial_pan_rad = 0.0);

  // Go to and hold a tilt (pan) angle, at the unit's maximum rate. Targets are clamped to the joint limits.
  // request_id: the SensingRequest::id this command executes (0: not a localizer request).
  void CommandTilt(double tilt_rad, uint64_t request_id = 0);
  void CommandPan(double pan_rad);
  // Sweep the tilt between the two angles at rate_rps (clamped to the unit's maximum rate), first towards
  // to_rad. passes < 0 sweeps until another command; otherwise the unit stops and holds after that many
  // endpoint arrivals (2 = from the current angle to `to` and back to `from`).
  void CommandTiltSweep(double from_rad, double to_rad, double rate_rps, int passes = -1, uint64_t request_id = 0);

  // Advances the joint motion by dt_s seconds.
  void Step(double dt_s);

  const PanTiltState& state() const { return state_; }
  bool sweeping() const { return sweeping_; }
  // Endpoint arrivals since the last CommandTiltSweep.
  int sweep_passes_done() const { return passes_done_; }
  // The half-sweep under way: one number per run, from one endpoint to the other, increasing with every new
  // sweep command and every endpoint arrival; -1 when the tilt is not sweeping.
  int sweep_index() const { return sweeping_ ? half_sweep_ : -1; }
  // The request id of the last tilt command.
  uint64_t request_id() const { return request_id_; }
  // True when the tilt axis is at its target and at rest (and no sweep is running).
  bool tilt_settled() const;

  // Encoder readings of the current true angles (quantised, with jitter; draws from the unit's generator).
  double ReadTiltEncoder();
  double ReadPanEncoder();

  // Pose of the laser in the base frame at the true joint angles.
  Eigen::Isometry3d T_base_laser() const { return LaserPoseInBase(params_, state_.tilt_rad, state_.pan_rad); }
  const PanTiltParams& params() const { return params_; }

 private:
  double ReadEncoder(double angle_rad);

  PanTiltParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  PanTiltState state_;
  double tilt_target_rad_ = 0.0;
  double pan_target_rad_ = 0.0;
  double tilt_rate_limit_rps_ = 0.0;
  bool sweeping_ = false;
  double sweep_from_rad_ = 0.0;
  double sweep_to_rad_ = 0.0;
  int passes_wanted_ = -1;
  int passes_done_ = 0;
  int half_sweep_ = -1;
  uint64_t request_id_ = 0;
};

}  // namespace simloc::sim
