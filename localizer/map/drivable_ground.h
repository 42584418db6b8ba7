// DrivableGround: which of a map's ground heights the robot could actually stand on, for the places where
// poses are drawn at random (a global start's particles, the benchmarks' poses). Map::GroundHeights says only
// that a patch is shallow and has free space above it, which an eave top, a wall top or a canopy rim also
// have. Here the robot's footprint (at any heading) must rest on ground patches that form a plane within the
// slope limit and a step tolerance, with head-room for the robot's height over every support point, and inside
// the world's terrain extent when it is given. Terrain following during tracking still uses GroundHeights.
#pragma once

#include <optional>
#include <vector>

#include "localizer/map/map.h"

namespace simloc {

struct DrivableGroundParams {
  // The chassis footprint [m] (the Pioneer's body.size_m). Heading is free, so the support is the disc that
  // holds the footprint at every yaw (radius half the diagonal) plus edge_margin_m.
  double footprint_length_m = 0.508;
  double footprint_width_m = 0.497;
  // A map knows an edge to within a cell (0.1 m for the default MLS map): the support reaches this far past the
  // footprint, so the robot never stands on the map's last cell before a drop.
  double edge_margin_m = 0.1;
  double height_m = 0.6;      // head-room needed above the support: the robot with its laser head
  double max_slope_rad = 0.35;  // ~20 deg: the Pioneer climbs a 35 % (19 deg) grade
  double max_step_m = 0.08;   // largest distance of a support point from the fitted plane (below the wheel radius)
  // The world's terrain (x, y) extent; candidates whose support leaves it are not ground. nullopt: no limit.
  std::optional<MapBounds> terrain_extent;

  double SupportRadiusM() const;
  void ValidateOrThrow() const;  // InputError for non-positive or non-finite sizes and limits
};

// True when the robot can stand at (x_m, y_m) on the ground patch at height z_m (one of GroundHeights(x, y)).
bool IsDrivable(const Map& map, double x_m, double y_m, double z_m, const DrivableGroundParams& params);

// The heights of GroundHeights(x_m, y_m) that pass IsDrivable, ascending.
std::vector<double> DrivableGroundHeights(const Map& map, double x_m, double y_m, const DrivableGroundParams& params);

}  // namespace simloc
