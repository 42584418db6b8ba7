// Closed-loop evaluation of a localizer in `simloc run`: builds the localizer a scenario's `localizer:` section
// asks for through MakeLocalizer (localizer/mcl/localizer_factory.h) on its map (localizer_map.h), records
// ground truth, odometry, estimates (as a RunSink) and per-update particle snapshots (as the localizer's update
// observer, particle_snapshots.h) while the runner runs, and at the end computes the metrics
// (localizer/evaluation/metrics.h), writes metrics.json and timing.json (metrics_json.h) and the pictures
// (plots.h), and checks the scenario's `expect:` entries (expectation_checks.h). It only wires those pieces.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <vector>

#include "localizer/common/localizer.h"
#include "localizer/evaluation/metrics.h"
#include "localizer/map/map.h"
#include "sim/evaluation/evaluation_sections.h"
#include "sim/evaluation/expectations.h"
#include "sim/evaluation/memory_samples.h"
#include "sim/evaluation/particle_snapshots.h"
#include "sim/evaluation/plots.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_runner.h"

namespace simloc::sim {

struct EvaluationParams {
  SnapshotParams snapshots;
  bool plots = true;  // trajectory.png, error.png, convergence.png
};

class ClosedLoopEvaluation final : public RunSink {
 public:
  // nullptr when the scenario has no `localizer:` section. Parses the sections (ParseEvaluationSections) and
  // loads or builds the map. Throws InputError naming the scenario's file, line and key.
  static std::unique_ptr<ClosedLoopEvaluation> Create(const Scenario& scenario, std::ostream* log,
                                                      const EvaluationParams& params = {});
  // `scenario` must outlive the evaluation. The localizer's own input checks are reported against the
  // scenario's `localizer:` section.
  ClosedLoopEvaluation(const Scenario& scenario, EvaluationSections sections, std::shared_ptr<const Map> map,
                       const EvaluationParams& params);
  ClosedLoopEvaluation(const ClosedLoopEvaluation&) = delete;
  ClosedLoopEvaluation& operator=(const ClosedLoopEvaluation&) = delete;

  // The localizer under test, for the runner to feed; owned by the evaluation.
  Localizer* localizer() { return localizer_.get(); }

  void OnGroundTruth(double stamp_s, const Eigen::Isometry3d& T_world_base) override;
  void OnOdometry(const Odometry& odometry, const Eigen::Isometry3d& T_world_odom) override;
  void OnEstimate(const PoseEstimate& estimate) override;

  // Metrics, files and expectation results; call once after the run. `log` (may be null) gets warnings.
  std::vector<ExpectationResult> Finish(const std::filesystem::path& out_dir, std::ostream* log);
  const LocalizationMetrics& metrics() const { return metrics_; }

 private:
  const Scenario& scenario_;
  EvaluationSections sections_;
  std::shared_ptr<const Map> map_;
  EvaluationParams params_;
  std::unique_ptr<Localizer> localizer_;

  RunTrajectories trajectories_;
  ParticleSnapshots snapshots_;
  std::vector<UpdateDiagnostics> diagnostics_;
  LocalizationMetrics metrics_;
  MemorySamples memory_;  // RSS every 60 s of simulated time (timing.json "memory", the soak's check)
  int nonfinite_estimates_ = 0;
  std::size_t RecordedBytes() const;
};

}  // namespace simloc::sim
