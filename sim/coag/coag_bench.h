// The COAG benchmark engine (`simloc bench coag`): feature extraction per sweep (sensing points per second of
// AssembleLevelSweep + Algorithm 1) on simulated sweeps at random campus poses, and one MCL cycle with the
// COAG model (motion prediction, terrain following, the sweep's feature beams cast and scored, normalisation,
// resampling: MclLocalizer's update wall time) at each sample count. Medians over repetitions.
#pragma once

#include <memory>
#include <vector>

#include "localizer/map/map.h"
#include "sim/coag/coag_table.h"

namespace simloc::sim {

struct CoagBenchParams {
  std::vector<int> particles = {1000, 100000};
  int sweeps = 20;         // sweeps whose extraction is timed
  int extraction_repeats = 20;  // timed passes over each sweep
  int cycles = 5;          // timed MCL cycles per sample count
  uint64_t seed = 1;
  int threads = 0;         // <= 0: all cores
  CoagTableParams sweep;   // tilt range and step, max range, COAG params
  void ValidateOrThrow() const;
};

struct CoagCycleTiming {
  int particles = 0;
  double median_ms = 0, min_ms = 0, max_ms = 0;
  // Process CPU time of the timed update, all threads (what a loaded machine cannot take away) [ms].
  double cpu_median_ms = 0;
  double median_beams = 0;  // feature beams scored per cycle
};

struct CoagBenchResult {
  double points_per_sweep_median = 0;
  double extraction_ms_median = 0;      // per sweep
  double extraction_points_per_s = 0;   // from the median sweep time and the median point count
  std::vector<CoagCycleTiming> cycles;
  int threads = 0;
};

CoagBenchResult RunCoagBench(const WorldRaycaster& world, const RobotDescription& robot, const Map& ground,
                             std::shared_ptr<const Map> reference, const CoagBenchParams& params);

}  // namespace simloc::sim
