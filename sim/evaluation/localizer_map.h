// The map a scenario's localizer runs on: the map file its `localizer.map` names, or the map built from the
// scenario's world and cached (the policy of which builds `simloc run` accepts and which seed a build gets).
#pragma once

#include <iosfwd>
#include <memory>

#include "localizer/map/map.h"
#include "sim/scenario/localizer_config.h"
#include "sim/scenario/scenario.h"

namespace simloc::sim {

// spec.file when given, else the map built from scenario.world, cached under spec.cache_dir
// (sim/mapping/map_cache.h: keyed by the world's files, the build parameters and the builder version).
// Prints a note to `log` (may be null) when it builds. Throws InputError for a build `simloc run` cannot do.
std::shared_ptr<const Map> LoadLocalizerMap(const MapSpec& spec, const Scenario& scenario, std::ostream* log);

}  // namespace simloc::sim
