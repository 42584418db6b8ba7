// The closed-loop simulation benchmark (see sim_bench.h).
#include "sim/bench/sim_bench.h"

#include <utility>

#include "localizer/common/input_error.h"

namespace simloc::sim {

void SimBenchParams::ValidateOrThrow() const {
  if (!(duration_s > 0 && duration_s <= kMaxScenarioDurationS))
    throw InputError("--duration", 0, "", "must be positive and at most 1e6 s");
  if (laser_threads < 1) throw InputError("--threads", 0, "", "must be >= 1");
}

SimBenchResult RunSimBench(Scenario scenario, const SimBenchParams& params) {
  params.ValidateOrThrow();
  SimBenchResult result;
  result.scenario = std::move(scenario);
  Scenario& s = result.scenario;
  s.duration_s = params.duration_s;
  s.physics_hz = 240.0;
  s.robot.laser.rate_hz = 75.0;
  s.robot.imu.rate_hz = 200.0;
  s.robot.odometry.rate_hz = 50.0;
  s.robot.camera.enabled = false;
  RunnerParams runner_params;
  runner_params.laser_threads = params.laser_threads;
  const MachineLoadMeter meter;
  ScenarioRunner runner(s, nullptr, runner_params);
  result.stats = runner.Run();
  result.load = meter.Finish();
  return result;
}

}  // namespace simloc::sim
