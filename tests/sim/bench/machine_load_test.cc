// Machine load: the `cpu` line of /proc/stat parsed into steal and total ticks, the steal share over an
// interval, and the meter's readings on this machine within their ranges.
#include "sim/bench/machine_load.h"

#include <gtest/gtest.h>

namespace simloc::sim {
namespace {

TEST(MachineLoadTest, ParsesTheAggregateCpuLine) {
  // user nice system idle iowait irq softirq steal guest guest_nice
  const auto t = ParseProcStatCpu("cpu  100 2 30 400 5 0 3 60 7 0\ncpu0 50 1 15 200 2 0 1 30 3 0\nintr 1\n");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->steal, 60u);
  EXPECT_EQ(t->total, 600u);  // guest is already inside user
  EXPECT_FALSE(ParseProcStatCpu("cpu0 1 2 3 4 5 6 7 8\n"));  // no aggregate line
  EXPECT_FALSE(ParseProcStatCpu("cpu  1 2 3\n"));            // too few fields
}

TEST(MachineLoadTest, StealShareOfAnInterval) {
  EXPECT_DOUBLE_EQ(StealShare(CpuTicks{10, 100}, CpuTicks{30, 300}), 0.1);
  EXPECT_DOUBLE_EQ(StealShare(CpuTicks{10, 100}, CpuTicks{10, 100}), -1.0);  // no tick passed
  EXPECT_DOUBLE_EQ(StealShare(std::nullopt, CpuTicks{10, 100}), -1.0);
}

TEST(MachineLoadTest, MeterReadsThisMachine) {
  ASSERT_TRUE(ReadCpuTicks());  // Linux
  const MachineLoadMeter meter;
  volatile double sink = 0;
  for (int i = 0; i < 20'000'000; ++i) sink = sink + 1e-9 * i;
  const MachineLoad load = meter.Finish();
  EXPECT_GE(load.load_average_1min, 0.0);
  EXPECT_LE(load.steal_share, 1.0);  // -1 only when no tick passed
}

}  // namespace
}  // namespace simloc::sim
