// Closed-loop simulation speed: a scenario run without a localizer in the benchmark's fixed configuration
// (physics 240 Hz, laser 75 Hz, IMU 200 Hz, odometry 50 Hz, no camera), whatever the scenario file says, so
// the real-time factor, laser rays/s and time split compare across scenarios and sessions. For
// `simloc bench sim`; the figures are measured, never asserted.
#pragma once

#include "sim/bench/machine_load.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_runner.h"

namespace simloc::sim {

struct SimBenchParams {
  double duration_s = 60.0;  // simulated; in (0, kMaxScenarioDurationS]
  int laser_threads = 1;
  void ValidateOrThrow() const;
};

struct SimBenchResult {
  Scenario scenario;  // as run: the fixed rates applied
  RunStats stats;
  MachineLoad load;
};

SimBenchResult RunSimBench(Scenario scenario, const SimBenchParams& params);

}  // namespace simloc::sim
