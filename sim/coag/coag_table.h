// COAG Table I (Kwon & Song, Section 3.4): at random drivable poses of a world, a full tilt sweep at the true
// pose by the simulated laser, its points classified by Algorithm 1 (localizer/coag), and each feature's range
// compared with the range ray-cast from the true pose in a reference map (the aerial elevation map, or the
// exact MLS map as the control): mean |measured - predicted| for CO+PCO, all four classes, NCO+UN, and for the
// unclassified points of the fixed 0 deg scan; per class its share of the features, and histograms.
// Also the picture of one sweep's classified points over the map (the paper's Fig. 9).
#pragma once

#include <Eigen/Geometry>
#include <Eigen/StdVector>
#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "localizer/coag/coag_model.h"
#include "localizer/map/map.h"
#include "sim/robot/robot_description.h"
#include "sim/world/world_raycaster.h"

namespace simloc::sim {

struct CoagTableParams {
  int poses = 1000;
  uint64_t seed = 1;
  // The sweep: from the first tilt to the second in steps (paper: 0 to 45 deg up, 1 deg); negative = up.
  double tilt_from_rad = 0.0;
  double tilt_to_rad = -45.0 * M_PI / 180.0;
  double tilt_step_rad = 1.0 * M_PI / 180.0;
  double max_range_m = 30.0;  // the laser's and the prediction's (paper: 30 m)
  CoagParams coag;
  double histogram_bin_m = 1.0;
  int histogram_bins = 30;  // the last bin holds everything beyond
  int threads = 0;          // <= 0: all cores
  void ValidateOrThrow() const;
};

struct CoagErrorStats {
  long beams = 0;
  double mean_abs_m = std::numeric_limits<double>::quiet_NaN();
  double median_abs_m = std::numeric_limits<double>::quiet_NaN();
  std::vector<long> histogram;  // counts of |error| per bin
};

struct CoagTableResult {
  int poses = 0;
  long sweep_points = 0;  // sensing points of all sweeps
  std::array<CoagErrorStats, kNumCoagClasses> per_class;
  std::array<double, kNumCoagClasses> share{};  // of all features
  CoagErrorStats co_pco, all, nco_un, unclassified;
};

// Base poses on the terrain (not on decks or roofs) that `ground` (an exact MLS map) calls drivable, random
// position and yaw, roll and pitch from the terrain; deterministic for a seed. A pose counts only where the
// robot fits: no solid within clearance_m of the base centre at the heights of the chassis and the laser (a
// pose half inside a wall, a trunk or a pole is not a place the robot could stand; 0 disables the check).
std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> RandomTerrainPoses(
    const WorldRaycaster& world, const Map& ground, int count, uint64_t seed, double clearance_m = 0.6);

// The base pose standing on the terrain at (x, y) with heading yaw_rad, roll and pitch from `ground` (as
// RandomTerrainPoses makes them).
Eigen::Isometry3d TerrainPose(const WorldDescription& world, const Map& ground, double x_m, double y_m, double yaw_rad);

// The scans of one sweep by a robot standing at T_world_base, as the localizer receives them (T_base_laser at
// each tilt), and the context (standing: no motion; the true roll and pitch as the IMU attitude).
struct StandingSweep {
  std::vector<LaserScan> scans;
  UpdateContext context;
};
StandingSweep SimulateStandingSweep(const WorldRaycaster& world, const RobotDescription& robot,
                                    const Eigen::Isometry3d& T_world_base, const CoagTableParams& params,
                                    uint64_t seed);

// One beam of Table I at one pose, with what it hit in the world and in the map (`simloc coag table
// --dump-beams`): the diagnostics of a prediction error. World frame throughout.
struct CoagBeamRecord {
  int pose = 0;
  int cls = -1;   // CoagClass, or -1 for a beam of the unclassified fixed-tilt scan
  int scan = 0;   // scan of the sweep (tilt step)
  double measured_m = 0.0, predicted_m = 0.0;
  Eigen::Vector3d origin_world = Eigen::Vector3d::Zero(), direction_world = Eigen::Vector3d::UnitX();
  std::string world_kind;  // what the true beam hit: "terrain" or the object's kind ("tree", "building", ...)
  int map_cell_i = -1, map_cell_j = -1;  // the map cell of the predicted hit (-1: none, max range)
  double map_cell_height_m = std::numeric_limits<double>::quiet_NaN();  // its top surface (elevation map only)
};

// The records of every beam (features of all classes, then the unclassified scan) at poses [first, first+count)
// of RandomTerrainPoses(params.seed); the same sweeps and predictions as RunCoagTable. With `at`, the one pose
// `at` instead (reported as pose 0).
std::vector<CoagBeamRecord> DumpCoagBeams(const WorldRaycaster& world, const RobotDescription& robot, const Map& ground,
                                          const Map& reference, const CoagTableParams& params, int first, int count,
                                          const std::optional<Eigen::Isometry3d>& at = std::nullopt);

// Table I over params.poses poses; predictions cast in `reference` from the true pose.
CoagTableResult RunCoagTable(const WorldRaycaster& world, const RobotDescription& robot, const Map& ground,
                             const Map& reference, const CoagTableParams& params);

// PNG of one sweep over `reference` (heights in grey, 0.1 m pixels, half_width_m around the robot): every
// sensing point as a small dark dot, the features coloured by class (CO green, PCO blue, NCO red, UN yellow),
// the robot as a white triangle. Throws InputError when the file cannot be written.
void WriteCoagSweepPicture(const Map& reference, const Eigen::Isometry3d& T_world_base, const CoagSweepResult& sweep,
                           double half_width_m, const std::filesystem::path& png);

}  // namespace simloc::sim
