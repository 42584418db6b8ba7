// Physics speed figures: a campus-sized synthetic world (rolling 200 m x 150 m heightfield at 0.25 m with
// trees, buildings and poles) and a timed drive of the robot on it. For `simloc bench physics` and the report;
// the figures are measured, never asserted in unit tests.
#pragma once

#include <cstdint>

#include "sim/robot/robot_description.h"
#include "sim/world/world_description.h"

namespace simloc::sim {

struct PhysicsBenchResult {
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
  double steps_per_s = 0.0;
  double real_time_factor = 0.0;  // sim seconds per wall second
  double cpu_seconds = 0.0;       // CPU time of the stepping thread (robust on a loaded machine)
  double cpu_real_time_factor = 0.0;
  int shapes = 0;
  int terrain_samples = 0;
  double distance_m = 0.0;  // how far the robot got (sanity: it really drove)
};

// Deterministic for a given seed. `objects` composite objects, each 1-3 primitive shapes.
WorldDescription MakeCampusLikeWorld(int objects, uint32_t seed);

// Drives the robot on a weaving course for `sim_seconds` at `step_hz` on one thread and times the steps only
// (construction and settling excluded).
PhysicsBenchResult RunPhysicsBench(const WorldDescription& world, double sim_seconds,
                                   const RobotDescription& robot = RobotDescription{}, double step_hz = 240.0);

}  // namespace simloc::sim
