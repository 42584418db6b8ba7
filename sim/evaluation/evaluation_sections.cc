// Scenario sections -> typed evaluation structs.
#include "sim/evaluation/evaluation_sections.h"

#include <utility>

namespace simloc::sim {

std::optional<EvaluationSections> ParseEvaluationSections(const Scenario& scenario) {
  if (!scenario.localizer_section) {
    if (scenario.expect_section) {
      // Only the run-level route_completed can be checked without an estimate.
      for (const std::string& key : scenario.expect_section->Keys()) {
        if (key != "route_completed")
          scenario.expect_section->Fail(key, "this expectation needs a `localizer:` section to measure against");
      }
      ParseExpectations(*scenario.expect_section);
    }
    return std::nullopt;
  }
  EvaluationSections sections;
  sections.localizer = ParseLocalizerConfig(*scenario.localizer_section, scenario);
  if (scenario.expect_section) sections.expectations = ParseExpectations(*scenario.expect_section);
  return sections;
}

LocalizerSpec LocalizerSpecFromConfig(const LocalizerConfig& config) {
  LocalizerSpec spec;
  spec.algorithm = config.algorithm;
  spec.mcl = config.mcl;
  spec.coag = config.coag;
  spec.active = config.active;
  spec.c2f = config.c2f;
  spec.mixture = config.mixture;
  return spec;
}

}  // namespace simloc::sim
