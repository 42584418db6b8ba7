// Map file or built-and-cached map for a scenario's localizer.
#include "sim/evaluation/localizer_map.h"

#include "localizer/common/input_error.h"
#include "localizer/map/map_io.h"
#include "sim/evaluation/scan_map.h"
#include "sim/mapping/map_cache.h"
#include "sim/world/world_loader.h"

namespace simloc::sim {

std::shared_ptr<const Map> LoadLocalizerMap(const MapSpec& spec, const Scenario& scenario, std::ostream* log) {
  if (!spec.file.empty()) return std::shared_ptr<const Map>(LoadMap(spec.file));
  if (spec.source == "scans") {
    if (spec.mapping_scenario_file.empty())
      throw InputError(scenario.source.string(), 0, "localizer.map.build.scenario",
                       "`source: scans` needs the mapping scenario whose scans make the map");
    return LoadOrBuildScanMap(spec.mapping_scenario_file, spec.cell_m, spec.cache_dir, log);
  }
  if (spec.kind == "mls" && spec.source != "geometry")
    throw InputError(scenario.source.string(), 0, "localizer.map.build.source", "an mls map is built from geometry");
  // `build: {world: ...}` builds the map of another world than the one the robot drives in (the wrong map).
  const WorldDescription world = spec.world_file.empty() ? WorldDescription{} : LoadWorld(spec.world_file);
  const WorldDescription& map_world = spec.world_file.empty() ? scenario.world : world;
  // Only the aerial survey draws errors; every other map of a world is the same whatever the seed.
  const uint64_t seed = spec.kind == "elevation" && spec.source == "aerial" ? map_world.seed : 0;
  return LoadOrBuildMap(map_world, spec.kind, spec.source, spec.cell_m, spec.cache_dir, seed, log);
}

}  // namespace simloc::sim
