// Closed-loop evaluation of the localizer in `simloc run`: builds the MclLocalizer a scenario's `localizer:`
// section asks for (loading or building and caching its map), records ground truth, odometry, estimates and
// per-update particle snapshots while the runner runs (as a RunSink and an update observer), and at the end
// computes the metrics (localizer/metrics.h), writes metrics.json (deterministic: no wall times),
// timing.json, trajectory.png (OpenCV top view over the map; the estimate coloured by its status), error.png
// (banded by status) and convergence.png (gnuplot; a warning instead when gnuplot is missing) and checks the
// scenario's `expect:` entries.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "localizer/map/map.h"
#include "localizer/mcl/mcl_localizer.h"
#include "localizer/evaluation/metrics.h"
#include "sim/evaluation/expectations.h"
#include "sim/scenario/localizer_config.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_runner.h"

namespace simloc::sim {

// The map a config names: its file, or the map built from the scenario's world, cached under
// spec.cache_dir (sim/map_cache.h: keyed by the world's files, the build parameters and the builder version).
// Prints a note to `log` (may be null) when it builds.
std::shared_ptr<const Map> LoadLocalizerMap(const MapSpec& spec, const Scenario& scenario, std::ostream* log);

nlohmann::json MetricsJson(const LocalizationMetrics& metrics, const std::vector<UpdateDiagnostics>& diagnostics);
// The value `expect:` compares for a metric name (booleans as 0 / 1).
double ExpectationMetricValue(const std::string& metric, const LocalizationMetrics& metrics);
// One result per expectation; a failure's message says the measured value and by how much it missed.
std::vector<ExpectationResult> EvaluateExpectations(const std::vector<Expectation>& expectations,
                                                    const LocalizationMetrics& metrics);

struct EvaluationParams {
  // Particle snapshots are stored in full until this many positions are held in total, then subsampled to
  // subsampled_particles per update (recorded as `subsampled` in metrics.json).
  std::size_t snapshot_budget_points = 8'000'000;
  std::size_t subsampled_particles = 2000;
  bool plots = true;
};

// The scenario's `localizer:` and `expect:` sections, parsed and checked without loading or building a map
// (what `simloc validate` checks); nullopt without a localizer section. Throws InputError naming the key.
std::optional<std::pair<LocalizerConfig, std::vector<Expectation>>> ParseEvaluationSections(const Scenario& scenario);

class ClosedLoopEvaluation final : public RunSink {
 public:
  // nullptr when the scenario has no `localizer:` section (an `expect:` section without one is bad input).
  static std::unique_ptr<ClosedLoopEvaluation> Create(const Scenario& scenario, std::ostream* log,
                                                      const EvaluationParams& params = {});
  ClosedLoopEvaluation(const Scenario& scenario, LocalizerConfig config, std::vector<Expectation> expectations,
                       std::shared_ptr<const Map> map, const EvaluationParams& params);

  MclLocalizer* localizer() { return localizer_.get(); }

  void OnGroundTruth(double stamp_s, const Eigen::Isometry3d& T_world_base) override;
  void OnOdometry(const Odometry& odometry, const Eigen::Isometry3d& T_world_odom) override;
  void OnEstimate(const PoseEstimate& estimate) override;

  // Metrics, files and expectation results; call once after the run. `log` (may be null) gets warnings.
  std::vector<ExpectationResult> Finish(const std::filesystem::path& out_dir, std::ostream* log);
  const LocalizationMetrics& metrics() const { return metrics_; }

 private:
  void WriteTrajectoryPng(const std::filesystem::path& file) const;
  void WritePlots(const std::filesystem::path& out_dir, std::ostream* log) const;

  const Scenario& scenario_;
  LocalizerConfig config_;
  std::vector<Expectation> expectations_;
  std::shared_ptr<const Map> map_;
  EvaluationParams params_;
  std::unique_ptr<MclLocalizer> localizer_;

  std::vector<StampedPose> ground_truth_, estimates_, odometry_world_;
  std::vector<ParticleSnapshot> snapshots_;
  std::vector<UpdateDiagnostics> diagnostics_;
  std::vector<StatusSample> statuses_;  // the estimate's status after each update, for the health metrics
  std::size_t snapshot_points_ = 0;
  LocalizationMetrics metrics_;
};

}  // namespace simloc::sim
