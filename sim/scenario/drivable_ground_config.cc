// Drivable-ground parameters from the world and robot descriptions (see drivable_ground_config.h).
#include "sim/scenario/drivable_ground_config.h"

#include <algorithm>

namespace simloc::sim {

DrivableGroundParams DrivableGroundFor(const WorldDescription& world, const RobotDescription& robot) {
  constexpr double kScannerHeadM = 0.1;  // the scanner housing above its beam plane
  DrivableGroundParams p;
  p.footprint_length_m = robot.body.size_m.x();
  p.footprint_width_m = robot.body.size_m.y();
  const double laser_z = (robot.pan_tilt.T_base_pantilt * robot.pan_tilt.T_pantilt_laser).translation().z();
  p.height_m = std::max(robot.body.ground_clearance_m + robot.body.size_m.z(), laser_z + kScannerHeadM);
  p.terrain_extent = TerrainExtent(world);
  return p;
}

std::optional<MapBounds> TerrainExtent(const WorldDescription& world) {
  const Heightfield& t = world.terrain;
  if (t.cols < 2 || t.rows < 2) return std::nullopt;
  return MapBounds{t.origin_x_m, t.origin_y_m, t.max_x_m(), t.max_y_m()};
}

}  // namespace simloc::sim
