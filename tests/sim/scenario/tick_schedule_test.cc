// Tests for the runner's one sensor scheduler: sample k fires at tick ceil(k * physics_hz / rate_hz), with no
// drift over long runs, never for rate 0, once per tick above the physics rate.
#include "sim/scenario/tick_schedule.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace simloc::sim {
namespace {

std::vector<int64_t> DueTicks(double rate_hz, double physics_hz, int64_t ticks) {
  TickSchedule schedule(rate_hz, physics_hz);
  std::vector<int64_t> due;
  for (int64_t tick = 0; tick < ticks; ++tick) {
    if (schedule.Due(tick)) due.push_back(tick);
  }
  return due;
}

TEST(TickScheduleTest, FiresOnTheFirstTickAtOrAfterEachSampleTime) {
  // 75 Hz on 240 Hz: k * 3.2 rounded up; k = 5 lands exactly on tick 16 and must not slip to 17.
  EXPECT_EQ(DueTicks(75, 240, 20), (std::vector<int64_t>{0, 4, 7, 10, 13, 16}));
  // 200 Hz on 240 Hz: ceil(k * 1.2) skips one tick in six.
  EXPECT_EQ(DueTicks(200, 240, 10), (std::vector<int64_t>{0, 2, 3, 4, 5, 6, 8, 9}));
  EXPECT_EQ(DueTicks(50, 240, 30), (std::vector<int64_t>{0, 5, 10, 15, 20, 24, 29}));
}

TEST(TickScheduleTest, NoDriftOverAnHour) {
  // 7 Hz on 240 Hz does not divide evenly; a schedule that added a rounded period would be off by hours' end.
  const int64_t ticks = 3600 * 240;
  const std::vector<int64_t> due = DueTicks(7, 240, ticks);
  EXPECT_EQ(static_cast<int64_t>(due.size()), 3600 * 7);
  TickSchedule schedule(7, 240);
  for (std::size_t k = 0; k < due.size(); k += 997) {
    EXPECT_EQ(due[k], schedule.DueTick(static_cast<int64_t>(k)));
    EXPECT_GE(due[k] * 7, static_cast<int64_t>(k) * 240);          // not early
    EXPECT_LT((due[k] - 1) * 7, static_cast<int64_t>(k) * 240);    // the first such tick
  }
}

TEST(TickScheduleTest, RateZeroNeverFiresAndFastRatesFireOncePerTick) {
  EXPECT_TRUE(DueTicks(0, 240, 1000).empty());
  EXPECT_EQ(DueTicks(1000, 240, 10).size(), 10u);
}

TEST(TickScheduleTest, SkippedTicksCatchUpWithOneSample) {
  TickSchedule schedule(100, 100);
  EXPECT_TRUE(schedule.Due(0));
  EXPECT_TRUE(schedule.Due(5));  // samples 1-5 were due; they come out as one
  EXPECT_FALSE(schedule.Due(5));
  EXPECT_TRUE(schedule.Due(6));
}

TEST(TickScheduleTest, RejectsANonPositivePhysicsRate) {
  EXPECT_THROW(TickSchedule(10, 0), std::invalid_argument);
}

}  // namespace
}  // namespace simloc::sim
