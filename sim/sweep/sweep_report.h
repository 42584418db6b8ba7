// DIR/report.md of a sweep: the configurations' table (runs, success rate with Wilson interval, each metric's
// mean, std and 95 % CI), every failed or broken run by seed, the comparisons with p-values and effect sizes,
// the bounds, and PNG plots made with gnuplot as the run plots are (sim/evaluation/plots.h): each metric against
// each swept parameter with 95 % CI error bars (against the configuration when nothing numeric is swept), each
// curve's per-update mean with a +-1 std band per configuration, and each histogram per configuration. The
// plots' data and scripts stay beside them in DIR/plots/; without gnuplot the report says so.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>

#include "sim/sweep/run_record.h"
#include "sim/sweep/sweep_summary.h"

namespace simloc::sim {

struct ReportInfo {
  std::string sweep_hash;
  std::string binary_version;
  std::string command;  // the command that regenerates the sweep
};

void WriteSweepReport(const std::filesystem::path& dir, const SweepSpec& spec, const SweepSummary& summary,
                      const std::map<std::string, RunRecord>& records, const ReportInfo& info, std::ostream* log);

}  // namespace simloc::sim
