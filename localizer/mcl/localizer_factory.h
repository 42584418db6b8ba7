// MakeLocalizer: the one place that turns a typed localizer spec into a running Localizer, so the closed-loop
// evaluation, benchmarks and a robot driver never construct a concrete localizer themselves. Today only passive
// MCL exists; active MCL, COAG and the coarse-to-fine camera localizer each become one more algorithm name with
// its params struct here and one more row in the factory's table (localizer_factory.cc), not a new code path
// in their callers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "localizer/coag/coag_features.h"
#include "localizer/common/localizer.h"
#include "localizer/map/map.h"
#include "localizer/mcl/active_tilt_policy.h"
#include "localizer/mcl/coarse_to_fine_localizer.h"
#include "localizer/mcl/mcl_localizer.h"
#include "localizer/mcl/mixture_mcl_localizer.h"

namespace simloc {

struct LocalizerSpec {
  std::string algorithm = "mcl";  // one of KnownLocalizerAlgorithms()
  MclParams mcl;                  // algorithm "mcl": passive Monte Carlo localization
  CoagParams coag;                // algorithm "coag": the same MCL with the COAG model (mcl.beam scores its beams)
  ActiveTiltParams active;        // algorithm "active_mcl": the same MCL with the active tilt policy (mcl.sensing unused)
  CoarseToFineParams c2f;         // algorithm "c2f": mcl plus camera place recognition (its database file)
  MixtureParams mixture;          // algorithm "mixture": mcl plus dual samples (Mixture MCL)
};

// The algorithm names MakeLocalizer accepts, in table order.
std::vector<std::string> KnownLocalizerAlgorithms();

// The localizer `spec.algorithm` names, on `map` (shared read-only, must not be null).
// Throws InputError (key "algorithm") for an unknown algorithm, and the InputError of the localizer's own
// checks (its params, e.g. a global region without drivable ground) unchanged.
std::unique_ptr<Localizer> MakeLocalizer(const LocalizerSpec& spec, std::shared_ptr<const Map> map);

}  // namespace simloc
