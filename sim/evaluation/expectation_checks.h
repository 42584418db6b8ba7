// Expectation checks: a scenario's `expect:` entries measured against a run's localization metrics, one
// ExpectationResult each, whose message says the measured value and by how much it missed.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "localizer/evaluation/metrics.h"
#include "sim/evaluation/expectations.h"
#include "sim/scenario/localizer_config.h"

namespace simloc::sim {

// What a run knows beyond the localization metrics.
struct RunFacts {
  double last_event_end_s = 0.0;  // end of the last event (a kidnap's time, a fault window's end); 0: none
  double odometry_position_error_mean_m = -1.0;  // dead reckoning against the truth; -1: not measured
  int nonfinite_estimates = 0;  // estimates with a NaN or infinite pose
  // Soak (memory_samples.h): RSS growth of the second half not explained by the run's recording [MB]; NaN: not
  // measured (an expectation on it then fails).
  double memory_growth_second_half_mb = std::numeric_limits<double>::quiet_NaN();
  // Largest per-event recovered_after_s (event_metrics.h) over the events with a stretch after them; -1: one
  // never recovered; 0 without such events.
  double event_recovered_after_s_max = 0.0;
};

// Seconds from `after_s` to the first estimate (at or after it) from which every later estimate is within
// `radius_m` of the truth; -1 when that never happens (also without estimates after `after_s`).
double RecoveredWithinS(const LocalizationMetrics& metrics, double after_s, double radius_m = 1.0);

// The value `expect:` compares for a metric name (booleans as 0 / 1). Throws InputError for an unknown name.
// recovered_within_s: RecoveredWithinS after facts.last_event_end_s ("never" is infinitely late).
double ExpectationMetricValue(const std::string& metric, const LocalizationMetrics& metrics,
                              const RunFacts& facts = {});

// One result per expectation, in order; route_completed is left to RouteCompletedCheck (the runner knows it).
std::vector<ExpectationResult> EvaluateExpectations(const std::vector<Expectation>& expectations,
                                                    const LocalizationMetrics& metrics, const RunFacts& facts = {});

// The end of the scenario's last event: a teleport's time, or a timed fault's at_s + duration_s.
double LastEventEndS(const Scenario& scenario);

// The route check of a run: `expect: route_completed: {equals: B}` when given; otherwise "true" for a route
// controller whose route ends (not a loop: a loop's laps are often cut by duration_s on purpose, so loops opt
// in), and no check for velocity scripts. nullopt: no check.
std::optional<ExpectationResult> RouteCompletedCheck(const Scenario& scenario, bool route_done, double route_progress_m);

}  // namespace simloc::sim
