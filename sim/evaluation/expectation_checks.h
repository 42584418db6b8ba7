// Expectation checks: a scenario's `expect:` entries measured against a run's localization metrics, one
// ExpectationResult each, whose message says the measured value and by how much it missed.
#pragma once

#include <string>
#include <vector>

#include "localizer/evaluation/metrics.h"
#include "sim/evaluation/expectations.h"
#include "sim/scenario/localizer_config.h"

namespace simloc::sim {

// The value `expect:` compares for a metric name (booleans as 0 / 1). Throws InputError for an unknown name.
double ExpectationMetricValue(const std::string& metric, const LocalizationMetrics& metrics);

// One result per expectation, in order.
std::vector<ExpectationResult> EvaluateExpectations(const std::vector<Expectation>& expectations,
                                                    const LocalizationMetrics& metrics);

}  // namespace simloc::sim
