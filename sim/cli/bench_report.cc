// Load average and steal time in bench outputs.
#include "sim/cli/bench_report.h"

#include <cstdio>

namespace simloc::cli {

void AddMachineLoadJson(nlohmann::json& j, const sim::MachineLoad& load) {
  j["load_average_1min"] = load.load_average_1min;
  j["steal_share"] = load.steal_share;
}

std::string MachineLoadLine(const sim::MachineLoad& load) {
  char buf[200];
  std::string steal = "unknown";
  if (load.steal_share >= 0) {
    std::snprintf(buf, sizeof(buf), "%.1f %% of CPU time", 100.0 * load.steal_share);
    steal = buf;
  }
  std::snprintf(buf, sizeof(buf), "load average %.2f, steal %s", load.load_average_1min, steal.c_str());
  return std::string(buf) + " (other jobs and the hypervisor lower the wall-clock figures)";
}

}  // namespace simloc::cli
