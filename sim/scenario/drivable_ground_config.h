// The localizer's drivable-ground test (localizer/map/drivable_ground.h) set up from the simulated world and
// robot: the terrain's extent from the world, the footprint and height from the robot file. The localizer takes
// these as plain numbers; it never sees the world or robot description.
#pragma once

#include <optional>

#include "localizer/map/drivable_ground.h"
#include "sim/robot/robot_description.h"
#include "sim/world/world_description.h"

namespace simloc::sim {

// Footprint = body.size_m (x, y); height = the higher of the chassis top and the laser's beam plane plus
// 0.1 m for the scanner head; terrain extent = the world's heightfield (none when the world has no terrain).
DrivableGroundParams DrivableGroundFor(const WorldDescription& world, const RobotDescription& robot);

// The (x, y) extent of the world's heightfield; nullopt when the world has no terrain.
std::optional<MapBounds> TerrainExtent(const WorldDescription& world);

}  // namespace simloc::sim
