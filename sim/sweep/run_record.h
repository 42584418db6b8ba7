// RunRecord: what a sweep keeps of one finished `simloc run`: its outcome (exit status, signal, timeout) and
// the values the sweep file asks for, taken from the run's metrics.json by dotted paths. A run's record file
// (DIR/records/KEY.json) is written atomically after the run ended; its presence is what makes the run count.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/sweep/sweep_file.h"

namespace simloc::sim {

enum class RunOutcome { kSuccess, kFailed, kBadInput, kCrash, kTimeout };
// "success" (exit 0), "failed" (exit 1: an expectation did not hold), "bad_input" (exit 2), "crash" (another
// exit code or a signal), "timeout" (killed after the sweep's timeout_s).
const char* RunOutcomeName(RunOutcome o);
std::optional<RunOutcome> RunOutcomeFromName(const std::string& name);
RunOutcome OutcomeFromStatus(int exit_code, int term_signal, bool timed_out);

struct RunRecord {
  std::string key;            // "c000_s7"
  std::string configuration;  // "c000"
  uint64_t seed = 0;
  RunOutcome outcome = RunOutcome::kCrash;
  int exit_code = -1;    // -1 when ended by a signal
  int term_signal = 0;   // 0 when it exited
  double wall_s = 0;     // kept out of results.csv and summary.json (not reproducible)
  std::map<std::string, std::optional<double>> metrics;  // nullopt: missing in metrics.json (or no file)
  std::map<std::string, std::vector<double>> series;     // curves and histograms
};

// Fills record.metrics and record.series from the text of a metrics.json (empty text: no file, all missing).
// Booleans read as 1 and 0. Throws std::runtime_error for text that is not JSON.
void ExtractRunValues(const std::string& metrics_json_text, const SweepSpec& spec, RunRecord& record);

std::string RunRecordJson(const RunRecord& record);
// Throws std::runtime_error naming `origin` for a malformed record.
RunRecord ParseRunRecord(const std::string& text, const std::string& origin);

}  // namespace simloc::sim
