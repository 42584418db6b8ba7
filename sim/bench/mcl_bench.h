// MCL update speed: milliseconds per update (motion + beam-model weighting + resampling + clustered
// estimate) on a map, per particle count. The particle cloud is Gaussian (0.5 m, 10 deg) around random
// drivable poses (fixed seed) and each scan is cast in the same map from its true pose with the robot's laser
// mount, so the work matches tracking. For `simloc bench mcl`; the figures are measured, never asserted.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "localizer/map/map.h"
#include "sim/bench/machine_load.h"

namespace simloc::sim {

struct MclBenchParams {
  std::vector<int> particles = {1000, 100000, 500000};  // each > 0
  int beams = 181;                                      // per scan, over 180 deg; > 0
  int threads = 1;                                      // of the beam model; > 0
  Eigen::Isometry3d T_base_laser = Eigen::Isometry3d::Identity();  // the robot's laser at tilt 0
  double max_range_m = 40.0;
  double seconds_per_size = 2.0;  // time budget per particle count, between min_updates and max_updates
  int min_updates = 3;
  int max_updates = 200;
  int poses = 16;  // random true poses; every update uses the next one
  uint64_t seed = 20240601;
  void ValidateOrThrow() const;  // InputError naming the option
};

struct MclBenchCase {
  int particles = 0;
  int updates = 0;
  double median_ms = 0.0;  // per update, wall clock: a shared machine's stalls move the mean, not the median
  double mean_ms = 0.0, max_ms = 0.0;
  double cpu_ms = 0.0;      // process CPU time per update (all threads)
  double predict_ms = 0.0;  // motion + terrain part of the mean
  double correct_rays_per_s = 0.0;
  double time_per_particle_vs_first = 1.0;  // 1.0: time grows exactly in proportion to the particles
};

struct MclBenchResult {
  int poses = 0;  // drivable true poses found
  std::vector<MclBenchCase> cases;  // in the order of params.particles
  MachineLoad load;
};

// Throws InputError when the map has no drivable cell. `on_case` (may be empty) sees each case when done,
// so a caller can print progress.
MclBenchResult RunMclBench(std::shared_ptr<const Map> map, const MclBenchParams& params,
                           const std::function<void(const MclBenchCase&)>& on_case = {});

}  // namespace simloc::sim
