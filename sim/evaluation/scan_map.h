// The MLS map a mapping run's own scans make (what the active-MCL paper localized in): the mapping scenario is
// run (physics and sensors only, no localizer), every scan's returns are placed at its ground-truth laser pose
// with their measured noise, and the points are binned into an MLS map covering the world. `simloc map build
// --source scans` and the scenario key `localizer.map.build: {source: scans, scenario: S}` share this code;
// the scenario key caches the map (sim/mapping/map_cache.h) under the bytes of the mapping scenario, its world
// and robot files and the cell size.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <vector>

#include "localizer/map/map.h"
#include "localizer/map/mls_map.h"
#include "sim/scenario/scenario.h"

namespace simloc::sim {

struct MappingRunPoints {
  std::vector<Eigen::Vector3f> points_world;  // every non-max-range return, world frame
  int64_t scans = 0;
  double sim_time_s = 0;
};

// Runs `mapping` to its end and collects its scans' returns at the ground-truth laser poses.
MappingRunPoints CollectMappingRunPoints(const Scenario& mapping);

// An MLS map of `world` with cells of `cell_m` from `points_world` (the grid covers the whole world).
MlsMap BuildScanMls(const WorldDescription& world, const std::vector<Eigen::Vector3f>& points_world, double cell_m);

// The map of `mapping_scenario_file`'s run at `cell_m`, from `cache_dir` or built (the mapping run and the
// binning) and saved there. Same files, same cell size -> the same map, whatever the run it is used in.
std::shared_ptr<const Map> LoadOrBuildScanMap(const std::filesystem::path& mapping_scenario_file, double cell_m,
                                              const std::filesystem::path& cache_dir, std::ostream* log);

}  // namespace simloc::sim
