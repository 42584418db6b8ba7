// Fans of laser beams from random sensor poses over a map's drivable ground: the common workload of the map
// benchmarks (raycast_bench.h, map_agreement_bench.h).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <numbers>
#include <vector>

#include "localizer/map/drivable_ground.h"
#include "localizer/map/map.h"

namespace simloc::sim {

inline constexpr int kFanBeams = 181;               // over 180 deg, like the robot's laser
inline constexpr double kFanRangeM = 30.0;
inline constexpr double kFanSensorHeightM = 0.5;    // above the ground
inline constexpr double kFanMaxTiltRad = 45.0 * std::numbers::pi / 180.0;

// Appends kFanBeams rays over 180 deg in the sensor's x-y plane (x forward), in the world frame.
void AppendFan(const Eigen::Isometry3d& T_world_sensor, std::vector<Ray>& rays);

// `count` sensor poses kFanSensorHeightM over random drivable surfaces of `ground` (a random level where there
// are several; only ground the robot of `drivable` could stand on, drivable_ground.h), random yaw, tilt
// -45..+45 deg; deterministic for a seed. Throws InputError when the map has almost no drivable ground.
std::vector<Eigen::Isometry3d> RandomGroundPoses(const Map& ground, int count, uint64_t seed,
                                                 const DrivableGroundParams& drivable = {});

}  // namespace simloc::sim
