// How busy the machine was during a benchmark: the 1-minute load average and the share of CPU time the
// hypervisor stole (the `steal` column of /proc/stat). On a shared or virtual machine both lower wall-clock
// figures, so every `simloc bench` output reports them beside its timings.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace simloc::sim {

// The aggregate `cpu` line of /proc/stat [clock ticks].
struct CpuTicks {
  uint64_t steal = 0;
  uint64_t total = 0;  // user + nice + system + idle + iowait + irq + softirq + steal (guest is inside user)
};

// Parses the first `cpu ` line of /proc/stat text; nullopt when there is none or it is malformed.
std::optional<CpuTicks> ParseProcStatCpu(std::string_view proc_stat);
// /proc/stat now; nullopt where it cannot be read (not Linux).
std::optional<CpuTicks> ReadCpuTicks();

struct MachineLoad {
  double load_average_1min = -1.0;  // -1: unknown
  double steal_share = -1.0;        // stolen / all CPU ticks over the interval, in [0, 1]; -1: unknown
};

// Steal share of the ticks between `before` and `after` (-1 when either is missing or no tick passed).
double StealShare(const std::optional<CpuTicks>& before, const std::optional<CpuTicks>& after);

// CPU time the calling thread has used [s] (CLOCK_THREAD_CPUTIME_ID): what a single-threaded benchmark loop
// costs whatever else the machine runs.
double ThreadCpuSeconds();

// Measures a benchmark's interval: construct before the timed work, call Finish() after it.
class MachineLoadMeter {
 public:
  MachineLoadMeter() : start_(ReadCpuTicks()) {}
  MachineLoad Finish() const;

 private:
  std::optional<CpuTicks> start_;
};

}  // namespace simloc::sim
