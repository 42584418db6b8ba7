// Load average (getloadavg) and steal time (/proc/stat).
#include "sim/bench/machine_load.h"

#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

namespace simloc::sim {

std::optional<CpuTicks> ParseProcStatCpu(std::string_view proc_stat) {
  std::istringstream in{std::string(proc_stat)};
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("cpu ", 0) != 0) continue;
    std::istringstream fields(line.substr(4));
    // user nice system idle iowait irq softirq steal
    uint64_t v[8] = {};
    for (uint64_t& x : v)
      if (!(fields >> x)) return std::nullopt;
    CpuTicks t;
    t.steal = v[7];
    for (uint64_t x : v) t.total += x;
    return t;
  }
  return std::nullopt;
}

std::optional<CpuTicks> ReadCpuTicks() {
  std::ifstream in("/proc/stat");
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ParseProcStatCpu(ss.str());
}

double StealShare(const std::optional<CpuTicks>& before, const std::optional<CpuTicks>& after) {
  if (!before || !after || after->total <= before->total || after->steal < before->steal) return -1.0;
  return static_cast<double>(after->steal - before->steal) / static_cast<double>(after->total - before->total);
}

MachineLoad MachineLoadMeter::Finish() const {
  MachineLoad m;
  double load[1] = {0.0};
  if (getloadavg(load, 1) == 1) m.load_average_1min = load[0];
  m.steal_share = StealShare(start_, ReadCpuTicks());
  return m;
}

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace simloc::sim
