// Localization metrics against ground truth: position and yaw errors of time-aligned estimates, the
// convergence rate R per update (share of particles within 1 m of the true position, COAG Eq. 3), global
// success by the COAG test (R = 1.0 within 15 resampling steps), the first update after which the estimate
// stayed within 1 m, and wall time per update; and the health metrics of the localizer's own status
// (EstimateStatus after each update): how often it said what, what it said at the end, how soon it said `lost`
// after an event (a kidnap) and how long it kept saying `tracking`. Pure functions over plain data, so the
// simulator, a dataset replay or a robot log can all feed them.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "localizer/common/localizer.h"
#include "localizer/common/messages.h"

namespace simloc {

struct StampedPose {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
};

// Particle positions after one update (possibly a deterministic subsample of the set, see `subsampled`).
struct ParticleSnapshot {
  double stamp_s = 0.0;
  int update_index = 0;
  bool resampled = false;
  bool subsampled = false;
  std::vector<Eigen::Vector3f> positions_m;
};

struct MetricsParams {
  double convergence_radius_m = 1.0;
  int success_within_resampling_steps = 15;
};

// The localizer's status in the estimate after one update (PoseEstimate::status), never from ground truth.
struct StatusSample {
  double stamp_s = 0.0;
  int update_index = 0;
  EstimateStatus status = EstimateStatus::kUncertain;
};

// Health metrics over the status samples of a run, in update order. "Never" is -1 in the int and seconds
// fields (expectations read it as infinitely late).
struct StatusMetrics {
  int num_updates = 0;
  std::vector<EstimateStatus> per_update;  // the samples' statuses, in order
  // Share of the updates' estimates per status (0 for all three without samples).
  double share_tracking = 0.0, share_uncertain = 0.0, share_lost = 0.0;
  std::optional<EstimateStatus> final_status;
  int first_lost_update = -1;      // update_index of the first `lost`
  int first_tracking_update = -1;  // update_index of the first `tracking`
  double first_tracking_s = -1.0;  // its stamp
  // The first `lost` at or after the first event (stamp >= event_s): how many updates that took, counting
  // the lost one (1 = the first update after the event said lost), and the seconds from the event to it.
  int lost_after_event_updates = -1;
  double lost_after_event_s = -1.0;
  int longest_tracking_updates = 0;  // most consecutive `tracking` updates
  int tracking_from_update = -1;     // first update_index from which every later update said `tracking`
};

// `event_stamps_s`: when the run's events (kidnaps) happened, in time order; may be empty.
StatusMetrics ComputeStatusMetrics(const std::vector<StatusSample>& samples, const std::vector<double>& event_stamps_s);

struct LocalizationMetrics {
  int num_estimates = 0;
  std::vector<double> estimate_stamps_s;
  std::vector<double> position_error_m;  // 3-D, per estimate
  std::vector<double> yaw_error_rad;     // absolute, per estimate
  double position_error_mean_m = 0, position_error_rms_m = 0, position_error_max_m = 0, position_error_final_m = 0;
  double yaw_error_mean_rad = 0, yaw_error_rms_rad = 0, yaw_error_max_rad = 0, yaw_error_final_rad = 0;
  // Over the estimates after convergence (equal to the above for tracking runs that never diverge).
  double position_error_mean_converged_m = 0, yaw_error_mean_converged_rad = 0;

  std::vector<double> update_stamps_s;
  std::vector<double> convergence_rate;  // R per snapshot
  std::vector<int> resampling_steps;     // resampling steps done up to and including each snapshot
  bool global_success = false;
  int success_update = -1;  // first update with R == 1.0 within the resampling budget
  int converged_after_update = -1;  // first update from which every later estimate is within the radius
  double wall_time_mean_ms = 0, wall_time_max_ms = 0;
  int num_updates = 0;
  StatusMetrics status;  // ComputeStatusMetrics; ComputeMetrics leaves it empty
};

// Ground truth at t by linear interpolation of position and slerp of rotation; nullopt outside its span.
std::optional<Eigen::Isometry3d> InterpolatePose(const std::vector<StampedPose>& trajectory, double stamp_s);

LocalizationMetrics ComputeMetrics(const std::vector<StampedPose>& ground_truth, const std::vector<StampedPose>& estimates,
                                   const std::vector<ParticleSnapshot>& snapshots,
                                   const std::vector<UpdateDiagnostics>& diagnostics, const MetricsParams& params = {});

}  // namespace simloc
