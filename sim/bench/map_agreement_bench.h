// Map agreement: how well each map's ray casts agree with the simulator's exact laser (WorldRaycaster) on
// fans from random ground poses. For `simloc bench map-agreement`; the figures are measured, never asserted.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "localizer/map/map.h"
#include "sim/bench/machine_load.h"
#include "sim/world/world_description.h"

namespace simloc::sim {

// Agreement on the beams whose exact ray hits one kind of surface (signed error = map range - exact range:
// negative when the map's surface stands out towards the sensor).
struct SurfaceAgreement {
  std::string surface;  // "terrain", an object kind ("building", "wall", ...), "trunk" / "canopy" for trees,
                        // or "vertical faces" (every beam whose exact hit has a normal within 20 deg of horizontal)
  std::size_t beams = 0;
  double signed_median_m = 0, median_abs_error_m = 0, share_within_0_1m = 0;
};

struct MapAgreement {
  double median_abs_error_m = 0, p95_abs_error_m = 0;  // over beams whose exact ray hits; a map miss counts as
                                                       // the fan range
  double share_within_0_1m = 0;
  double share_truth_hits = 0;       // beams whose exact ray hits
  double share_misses_agreeing = 0;  // of the exact misses, the share the map misses too
  std::vector<SurfaceAgreement> by_surface;  // ascending by name, "vertical faces" last
};

struct MapAgreementResult {
  int poses = 0;
  std::size_t beams = 0;
  std::vector<MapAgreement> maps;  // in the order given
  MachineLoad load;
};

// `poses` fans (ray_fans.h) from random drivable ground poses of maps[0] (DrivableGroundParams defaults: the
// Pioneer's footprint, inside the world's terrain), shared by every map. maps must not be empty and hold no null.
MapAgreementResult RunMapAgreement(const WorldDescription& world, const std::vector<const Map*>& maps, int poses,
                                   uint64_t seed);

}  // namespace simloc::sim
