// Terrain generators for the world loader: flat grids, seeded smooth-noise relief with a slope limit, and
// flattening along paths so that roads are drivable. Implementation detail of sim/world_loader.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/world/world_description.h"

namespace simloc::sim::internal {

struct GridSpec {
  double size_x_m = 100.0;
  double size_y_m = 100.0;
  double origin_x_m = -50.0;
  double origin_y_m = -50.0;
  double cell_m = 1.0;
};

// A grid covering [origin, origin + size] with samples every cell_m (rounded to whole cells), all at height_m.
Heightfield MakeFlatTerrain(const GridSpec& grid, double height_m);

struct NoiseOctave {
  double wavelength_m = 50.0;  // lattice spacing of this octave's value noise
  double amplitude_m = 1.0;    // peak deviation
};

struct ProceduralTerrainParams {
  GridSpec grid;
  double base_height_m = 0.0;
  std::vector<NoiseOctave> octaves;
  uint64_t seed = 0;
  double max_slope_deg = 90.0;  // the relief is scaled about its mean until no triangle is steeper
};

Heightfield GenerateProceduralTerrain(const ProceduralTerrainParams& params);

// Steepest triangle of the surface, degrees.
double MaxSlopeDeg(const Heightfield& terrain);

struct FlattenParams {
  double margin_m = 0.5;       // flat beyond the path edge on each side
  double blend_m = 6.0;        // then blends back to the natural terrain over this distance
  double smooth_m = 12.0;      // moving-average window of the height profile along the path
  double max_slope_deg = 6.0;  // along-path slope limit of the profile (peaks are cut)
};

// Replaces the terrain across the path by a smoothed, slope-limited profile along it (no cross slope).
void FlattenAlongPath(const WorldPath& path, const FlattenParams& params, Heightfield* terrain);

}  // namespace simloc::sim::internal
