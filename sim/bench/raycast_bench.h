// Map ray-casting speed: CastBatch over a fixed set of rays, timed per thread count (warm-up pass, then passes
// until a minimum time), with wall and CPU time and whether every thread count gave the same ranges. For
// `simloc bench raycast`; the figures are measured, never asserted.
#pragma once

#include <vector>

#include "localizer/map/map.h"
#include "sim/bench/machine_load.h"

namespace simloc::sim {

struct RaycastBenchParams {
  std::vector<int> thread_counts = {1, 2};  // each > 0
  double max_range_m = 30.0;
  double min_seconds = 1.0;  // per thread count
  void ValidateOrThrow() const;
};

struct RaycastRun {
  int threads = 0;
  int passes = 0;
  double rays_per_s = 0.0;      // wall clock
  double rays_per_cpu_s = 0.0;  // per process CPU second: what other jobs on the machine do not change
  double cpu_per_wall = 0.0;    // cores busy
};

struct RaycastBenchResult {
  std::vector<RaycastRun> runs;  // in the order of params.thread_counts
  std::vector<float> ranges_m;   // of the first thread count, one per ray; -1 = no hit within max_range_m
  std::size_t hits = 0;
  bool identical_across_threads = true;
  MachineLoad load;
};

RaycastBenchResult RunRaycastBench(const Map& map, const std::vector<Ray>& rays, const RaycastBenchParams& params);

}  // namespace simloc::sim
