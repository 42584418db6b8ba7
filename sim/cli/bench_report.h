// What every `simloc bench` output reports beside its timings: the machine's load average and steal time over
// the benchmark (sim/bench/machine_load.h), as JSON keys and as one line of text.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sim/bench/machine_load.h"

namespace simloc::cli {

// Sets "load_average_1min" and "steal_share" (-1: unknown) in `j`.
void AddMachineLoadJson(nlohmann::json& j, const sim::MachineLoad& load);
// "load average 2.31, steal 0.4 % of CPU time (other jobs and the hypervisor lower the wall-clock figures)".
std::string MachineLoadLine(const sim::MachineLoad& load);

}  // namespace simloc::cli
