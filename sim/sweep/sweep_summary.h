// The statistics of a sweep's records: per configuration the outcomes, the success rate with its Wilson
// interval and each metric's summary; per comparison Welch's t-test and the Mann-Whitney U test with effect
// sizes; each bound with whether it held. Written as DIR/results.csv (one row per run) and DIR/summary.json.
// Both depend only on the sweep file and the records' outcomes and values (no wall times), so an interrupted
// and resumed sweep writes the same bytes as an uninterrupted one.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/sweep/run_record.h"
#include "sim/sweep/statistics.h"
#include "sim/sweep/sweep_file.h"
#include "sim/sweep/sweep_plan.h"

namespace simloc::sim {

struct ConfigurationSummary {
  std::size_t index = 0;
  int planned = 0, complete = 0;
  std::map<std::string, int> outcomes;  // by RunOutcomeName
  int successes = 0;
  std::optional<RateInterval> success;  // over complete runs
  std::map<std::string, std::optional<SampleSummary>> metrics;  // nullopt: no run had the value
  std::map<std::string, int> metric_missing;                    // complete runs without the value
};

struct ComparisonResult {
  const ComparisonSpec* spec = nullptr;
  int n_a = 0, n_b = 0;
  std::optional<WelchResult> welch;
  std::optional<MannWhitneyResult> mann_whitney;
};

struct BoundResult {
  const BoundSpec* spec = nullptr;
  std::size_t configuration = 0;
  bool ok = false;
  std::string measured;
};

struct SweepSummary {
  int planned = 0, complete = 0;
  std::vector<std::string> missing;  // keys of planned runs without a record
  std::vector<const RunRecord*> broken;  // crash, timeout or bad input
  std::vector<const RunRecord*> failed;  // an expectation did not hold
  std::vector<ConfigurationSummary> configurations;
  std::vector<ComparisonResult> comparisons;
  std::vector<BoundResult> bounds;
  // 0: every planned run complete, none broken, every bound held; 1 otherwise.
  int exit_code() const;
};

// `records` by key; `plan` is the full plan (every shard).
SweepSummary Summarize(const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                       const std::map<std::string, RunRecord>& records);

void WriteResultsCsv(const std::filesystem::path& file, const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                     const std::map<std::string, RunRecord>& records);
void WriteSummaryJson(const std::filesystem::path& file, const SweepSpec& spec, const SweepSummary& summary,
                      const std::string& sweep_hash);
// One line per configuration, failed/broken runs and bounds: what the sweep command prints at the end.
std::string SummaryText(const SweepSpec& spec, const SweepSummary& summary);

}  // namespace simloc::sim
