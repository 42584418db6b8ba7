// Closed-loop evaluation: wires the localizer factory, the recording of a run, the metrics, their files, the
// pictures and the expectation checks.
#include "sim/evaluation/closed_loop_evaluation.h"

#include <algorithm>
#include <ostream>
#include <utility>

#include "localizer/common/atomic_file.h"
#include "localizer/common/input_error.h"
#include "sim/evaluation/expectation_checks.h"
#include "sim/evaluation/localizer_map.h"
#include "sim/evaluation/metrics_json.h"

namespace simloc::sim {

std::unique_ptr<ClosedLoopEvaluation> ClosedLoopEvaluation::Create(const Scenario& scenario, std::ostream* log,
                                                                   const EvaluationParams& params) {
  std::optional<EvaluationSections> sections = ParseEvaluationSections(scenario);
  if (!sections) return nullptr;
  std::shared_ptr<const Map> map = LoadLocalizerMap(sections->localizer.map, scenario, log);
  return std::make_unique<ClosedLoopEvaluation>(scenario, std::move(*sections), std::move(map), params);
}

ClosedLoopEvaluation::ClosedLoopEvaluation(const Scenario& scenario, EvaluationSections sections,
                                           std::shared_ptr<const Map> map, const EvaluationParams& params)
    : scenario_(scenario), sections_(std::move(sections)), map_(std::move(map)), params_(params),
      snapshots_(params.snapshots) {
  try {
    localizer_ = MakeLocalizer(LocalizerSpecFromConfig(sections_.localizer), map_);
  } catch (const InputError& e) {
    // The localizer's own checks (e.g. a region with no drivable ground) point at the scenario section.
    if (!scenario_.localizer_section) throw;
    scenario_.localizer_section->Fail(e.key(), e.reason());
  }
  localizer_->SetUpdateObserver([this](const UpdateDiagnostics& d, const ParticleSet& particles,
                                       const PoseEstimate& estimate) {
    diagnostics_.push_back(d);
    trajectories_.statuses.push_back({d.stamp_s, d.update_index, estimate.status});
    snapshots_.Add(d, particles);
  });
}

std::size_t ClosedLoopEvaluation::RecordedBytes() const {
  const RunTrajectories& t = trajectories_;
  std::size_t bytes = (t.ground_truth.size() + t.estimates.size() + t.odometry.size()) * sizeof(StampedPose) +
                      t.statuses.size() * sizeof(StatusSample) + diagnostics_.size() * sizeof(UpdateDiagnostics) +
                      snapshots_.snapshots().size() * sizeof(ParticleSnapshot) +
                      snapshots_.stored_points() * sizeof(Eigen::Vector3f);
  return bytes;
}

void ClosedLoopEvaluation::OnGroundTruth(double stamp_s, const Eigen::Isometry3d& T_world_base) {
  if (memory_.Due(stamp_s)) memory_.Add({stamp_s, ResidentSetBytes(), RecordedBytes()});
  std::vector<StampedPose>& truth = trajectories_.ground_truth;
  if (!truth.empty() && stamp_s <= truth.back().stamp_s) {
    truth.back().T_world_base = T_world_base;  // the same instant logged twice (rate and scan time)
    return;
  }
  truth.push_back({stamp_s, T_world_base});
}

void ClosedLoopEvaluation::OnOdometry(const Odometry& odometry, const Eigen::Isometry3d& T_world_odom) {
  trajectories_.odometry.push_back({odometry.stamp_s, T_world_odom * odometry.T_odom_base});
}

void ClosedLoopEvaluation::OnEstimate(const PoseEstimate& estimate) {
  // Diagnostics arrive through the observer: drain the localizer's own queue so that it does not grow.
  localizer_->TakeDiagnostics();
  if (!estimate.T_world_base.matrix().allFinite()) ++nonfinite_estimates_;
  if (!estimate.valid) return;
  std::vector<StampedPose>& estimates = trajectories_.estimates;
  if (!estimates.empty() && estimate.stamp_s <= estimates.back().stamp_s) {
    estimates.back().T_world_base = estimate.T_world_base;
    return;
  }
  estimates.push_back({estimate.stamp_s, estimate.T_world_base});
}

std::vector<ExpectationResult> ClosedLoopEvaluation::Finish(const std::filesystem::path& out_dir, std::ostream* log) {
  // Diagnostics also arrive through the observer; drain the localizer's queue so it does not grow.
  localizer_->TakeDiagnostics();
  // The last memory sample before the metrics allocate anything.
  const double end_s = trajectories_.ground_truth.empty() ? 0.0 : trajectories_.ground_truth.back().stamp_s;
  memory_.Add({end_s, ResidentSetBytes(), RecordedBytes()});
  metrics_ = ComputeMetrics(trajectories_.ground_truth, trajectories_.estimates, snapshots_.snapshots(), diagnostics_);
  std::vector<double> event_stamps_s;
  for (const ScenarioEvent& e : scenario_.events) event_stamps_s.push_back(e.at_s);
  metrics_.status = ComputeStatusMetrics(trajectories_.statuses, event_stamps_s);
  std::filesystem::create_directories(out_dir);
  const LocalizerConfig& config = sections_.localizer;
  RunFacts facts;
  facts.last_event_end_s = LastEventEndS(scenario_);
  const LocalizationMetrics odometry_metrics =
      ComputeMetrics(trajectories_.ground_truth, trajectories_.odometry, {}, {});
  if (!trajectories_.odometry.empty()) facts.odometry_position_error_mean_m = odometry_metrics.position_error_mean_m;
  facts.nonfinite_estimates = nonfinite_estimates_;
  facts.memory_growth_second_half_mb = memory_.UnexplainedGrowthSecondHalfMb();
  std::vector<EventSpan> events;
  // Events at or after the run's end (a --duration shorter than the file's) never happened.
  for (const ScenarioEvent& e : scenario_.events)
    if (e.at_s < scenario_.duration_s) events.push_back({ScenarioEventKindName(e.kind), e.at_s, e.duration_s});
  const std::vector<EventMetrics> event_metrics =
      ComputeEventMetrics(events, metrics_, odometry_metrics, trajectories_.statuses, end_s);
  for (const EventMetrics& e : event_metrics) {
    if (!(e.next_s > e.end_s) || facts.event_recovered_after_s_max < 0) continue;
    facts.event_recovered_after_s_max =
        e.recovered_after_s < 0 ? -1.0 : std::max(facts.event_recovered_after_s_max, e.recovered_after_s);
  }
  std::vector<ExpectationResult> results = EvaluateExpectations(sections_.expectations, metrics_, facts);

  MetricsRunInfo info;
  info.map_kind = map_->Kind();
  info.map = config.map;
  info.particles = config.mcl.filter.num_particles;
  info.global_init = config.mcl.init == MclParams::InitMode::kGlobal;
  info.convergence_rate_from_subsampled_snapshots = snapshots_.any_subsampled();
  info.events = event_metrics;
  info.nonfinite_estimates = nonfinite_estimates_;
  WriteFileAtomically(out_dir / "metrics.json", MetricsJsonText(metrics_, diagnostics_, info, results));
  // The run's model's budget: the likelihood-field model's with noise.field, else the beam model's.
  const int beams_per_update = config.mcl.field ? config.mcl.field->max_beams : config.mcl.beam.max_beams;
  WriteFileAtomically(out_dir / "timing.json",
                      TimingJsonText(metrics_, config.mcl.filter.num_particles, beams_per_update, &diagnostics_,
                                     &memory_));
  if (params_.plots) {
    try {
      WriteTrajectoryPng(out_dir / "trajectory.png", *map_, trajectories_);
    } catch (const std::exception& e) {
      if (log) *log << "warning: trajectory.png: " << e.what() << "\n";
    }
    WritePlots(out_dir, scenario_.name, metrics_, diagnostics_, log);
  }
  return results;
}

}  // namespace simloc::sim
