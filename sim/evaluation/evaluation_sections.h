// The scenario's `localizer:` and `expect:` sections as typed structs, parsed once at the edge (what `simloc
// validate` checks and `simloc run` evaluates), and the one conversion of the localizer section into the
// LocalizerSpec that MakeLocalizer (localizer/mcl/localizer_factory.h) builds a localizer from.
#pragma once

#include <optional>
#include <vector>

#include "localizer/mcl/localizer_factory.h"
#include "sim/scenario/localizer_config.h"
#include "sim/scenario/scenario.h"

namespace simloc::sim {

struct EvaluationSections {
  LocalizerConfig localizer;
  std::vector<Expectation> expectations;
};

// Parsed and checked without loading or building a map; nullopt without a localizer section (an `expect:`
// section without one is bad input). Throws InputError naming the file, line and key.
std::optional<EvaluationSections> ParseEvaluationSections(const Scenario& scenario);

// The localizer a config asks for. Today every config is passive MCL; a config key that picks another
// algorithm maps onto LocalizerSpec::algorithm here and nowhere else.
LocalizerSpec LocalizerSpecFromConfig(const LocalizerConfig& config);

}  // namespace simloc::sim
