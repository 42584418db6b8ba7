// The sensor tick schedule of the scenario runner.
#include "sim/scenario/tick_schedule.h"

#include <cmath>
#include <stdexcept>

namespace simloc::sim {

TickSchedule::TickSchedule(double rate_hz, double physics_hz) : rate_hz_(rate_hz), physics_hz_(physics_hz) {
  if (!(physics_hz > 0)) throw std::invalid_argument("TickSchedule: physics_hz must be positive");
}

bool TickSchedule::Due(int64_t tick) {
  if (rate_hz_ <= 0) return false;
  if (tick < DueTick(next_k_)) return false;
  while (DueTick(next_k_) <= tick) ++next_k_;
  return true;
}

int64_t TickSchedule::DueTick(int64_t k) const {
  // The tiny slack keeps exact multiples (k * 240 / 75 = 16 at k = 5) on their own tick despite rounding.
  const long double ticks = static_cast<long double>(k) * physics_hz_ / rate_hz_;
  return static_cast<int64_t>(std::ceil(ticks - 1e-9L));
}

}  // namespace simloc::sim
