// TickSchedule: when a periodic sensor fires inside the fixed-step physics loop. Sample k of a sensor at rate r
// is due at the first physics tick n with n / physics_hz >= k / r, i.e. n = ceil(k * physics_hz / r), computed
// from k every time so no rounding accumulates (75 Hz on 240 Hz ticks fires at 0, 4, 7, 10, 13, 16, ...). This is
// the one scheduler the scenario runner uses for the laser, IMU, odometry, ground truth and periodic camera.
#pragma once

#include <cstdint>

namespace simloc::sim {

class TickSchedule {
 public:
  // rate_hz <= 0: never due. @pre physics_hz > 0 (throws std::invalid_argument otherwise).
  TickSchedule(double rate_hz, double physics_hz);

  // True when a sample falls due at `tick` (call with non-decreasing ticks). A rate above the physics rate
  // fires once per tick: the samples that fall inside one tick come out as one.
  bool Due(int64_t tick);

  // Tick of sample k.
  int64_t DueTick(int64_t k) const;

 private:
  double rate_hz_;
  double physics_hz_;
  int64_t next_k_ = 0;
};

}  // namespace simloc::sim
