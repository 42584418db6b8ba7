// metrics.json and timing.json of a closed-loop run (format: docs/localizer.md). metrics.json is deterministic
// (values rounded to 1e-6, no wall times) so that the same seed gives the same bytes; wall times go to
// timing.json. The JSON library stays inside metrics_json.cc.
#pragma once

#include <string>
#include <vector>

#include "localizer/common/localizer.h"
#include "localizer/evaluation/event_metrics.h"
#include "localizer/evaluation/metrics.h"
#include "sim/evaluation/expectations.h"
#include "sim/evaluation/memory_samples.h"
#include "sim/scenario/localizer_config.h"

namespace simloc::sim {

// What metrics.json records of the run's setup beside the metrics.
struct MetricsRunInfo {
  std::string map_kind;  // Map::Kind() of the map the localizer ran on
  MapSpec map;           // the map the scenario asked for (file, or the build)
  int particles = 0;
  bool global_init = false;  // "init": "global", else "tracking"
  bool convergence_rate_from_subsampled_snapshots = false;
  std::vector<EventMetrics> events;  // the scenario's events, in order ("events" only when there are any)
  int nonfinite_estimates = 0;       // estimates with a NaN or infinite pose ("nonfinite_estimates" when > 0)
};

// The text of metrics.json (2-space indented, ending in a newline).
std::string MetricsJsonText(const LocalizationMetrics& metrics, const std::vector<UpdateDiagnostics>& diagnostics,
                            const MetricsRunInfo& info, const std::vector<ExpectationResult>& expectations);

// The text of timing.json: update wall times, updates, particles and beams per update.
// diagnostics (optional): adds the active policy's decision times when there are any. memory (optional): adds
// "memory": the RSS samples and the second half's growth (memory_samples.h; not deterministic, so not in
// metrics.json).
std::string TimingJsonText(const LocalizationMetrics& metrics, int particles, int beams_per_update,
                           const std::vector<UpdateDiagnostics>* diagnostics = nullptr,
                           const MemorySamples* memory = nullptr);

}  // namespace simloc::sim
