// Localization metrics.
#include "localizer/evaluation/metrics.h"

#include <algorithm>
#include <cmath>

#include "localizer/common/pose.h"

namespace simloc {

std::optional<Eigen::Isometry3d> InterpolatePose(const std::vector<StampedPose>& trajectory, double stamp_s) {
  if (trajectory.empty()) return std::nullopt;
  constexpr double kSlack_s = 1e-6;
  if (stamp_s < trajectory.front().stamp_s - kSlack_s || stamp_s > trajectory.back().stamp_s + kSlack_s)
    return std::nullopt;
  auto it = std::lower_bound(trajectory.begin(), trajectory.end(), stamp_s,
                             [](const StampedPose& p, double t) { return p.stamp_s < t; });
  if (it == trajectory.begin()) return trajectory.front().T_world_base;
  if (it == trajectory.end()) return trajectory.back().T_world_base;
  const StampedPose& b = *it;
  const StampedPose& a = *(it - 1);
  const double span = b.stamp_s - a.stamp_s;
  const double u = span > 0 ? std::clamp((stamp_s - a.stamp_s) / span, 0.0, 1.0) : 0.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = (1 - u) * a.T_world_base.translation() + u * b.T_world_base.translation();
  const Eigen::Quaterniond qa(a.T_world_base.linear()), qb(b.T_world_base.linear());
  T.linear() = qa.slerp(u, qb).toRotationMatrix();
  return T;
}

LocalizationMetrics ComputeMetrics(const std::vector<StampedPose>& ground_truth, const std::vector<StampedPose>& estimates,
                                   const std::vector<ParticleSnapshot>& snapshots,
                                   const std::vector<UpdateDiagnostics>& diagnostics, const MetricsParams& params) {
  LocalizationMetrics m;
  for (const StampedPose& e : estimates) {
    const auto truth = InterpolatePose(ground_truth, e.stamp_s);
    if (!truth) continue;
    m.estimate_stamps_s.push_back(e.stamp_s);
    m.position_error_m.push_back((e.T_world_base.translation() - truth->translation()).norm());
    const double yaw_e = RpyFromRotation(e.T_world_base.linear()).yaw_rad;
    const double yaw_t = RpyFromRotation(truth->linear()).yaw_rad;
    m.yaw_error_rad.push_back(std::abs(WrapAngle(yaw_e - yaw_t)));
  }
  m.num_estimates = static_cast<int>(m.position_error_m.size());
  auto summarize = [](const std::vector<double>& v, std::size_t from, double& mean, double* rms, double* max) {
    if (from >= v.size()) return;
    double sum = 0, sum_sq = 0, mx = 0;
    for (std::size_t i = from; i < v.size(); ++i) {
      sum += v[i];
      sum_sq += v[i] * v[i];
      mx = std::max(mx, v[i]);
    }
    const double n = static_cast<double>(v.size() - from);
    mean = sum / n;
    if (rms) *rms = std::sqrt(sum_sq / n);
    if (max) *max = mx;
  };
  summarize(m.position_error_m, 0, m.position_error_mean_m, &m.position_error_rms_m, &m.position_error_max_m);
  summarize(m.yaw_error_rad, 0, m.yaw_error_mean_rad, &m.yaw_error_rms_rad, &m.yaw_error_max_rad);
  if (m.num_estimates > 0) {
    m.position_error_final_m = m.position_error_m.back();
    m.yaw_error_final_rad = m.yaw_error_rad.back();
  }

  // Converged after: the first update later than the last estimate outside the radius.
  double last_bad_stamp = -1e300;
  bool any_bad = false;
  std::size_t first_good_estimate = 0;
  for (std::size_t i = 0; i < m.position_error_m.size(); ++i)
    if (m.position_error_m[i] > params.convergence_radius_m) {
      last_bad_stamp = m.estimate_stamps_s[i];
      any_bad = true;
      first_good_estimate = i + 1;
    }
  if (m.num_estimates > 0 && first_good_estimate < m.position_error_m.size()) {
    if (!any_bad) {
      m.converged_after_update = 0;
    } else {
      for (const UpdateDiagnostics& d : diagnostics)
        if (d.stamp_s > last_bad_stamp) {
          m.converged_after_update = d.update_index;
          break;
        }
    }
    summarize(m.position_error_m, first_good_estimate, m.position_error_mean_converged_m, nullptr, nullptr);
    summarize(m.yaw_error_rad, first_good_estimate, m.yaw_error_mean_converged_rad, nullptr, nullptr);
  }

  int resampling_steps = 0;
  for (const ParticleSnapshot& s : snapshots) {
    if (s.resampled) ++resampling_steps;
    const auto truth = InterpolatePose(ground_truth, s.stamp_s);
    double rate = 0.0;
    if (truth && !s.positions_m.empty()) {
      const Eigen::Vector3f p_true = truth->translation().cast<float>();
      const float r2 = static_cast<float>(params.convergence_radius_m * params.convergence_radius_m);
      std::size_t inside = 0;
      for (const Eigen::Vector3f& p : s.positions_m) inside += (p - p_true).squaredNorm() <= r2;
      rate = static_cast<double>(inside) / static_cast<double>(s.positions_m.size());
    }
    m.update_stamps_s.push_back(s.stamp_s);
    m.convergence_rate.push_back(rate);
    m.resampling_steps.push_back(resampling_steps);
    if (!m.global_success && rate >= 1.0 && resampling_steps <= params.success_within_resampling_steps) {
      m.global_success = true;
      m.success_update = s.update_index;
    }
  }

  m.num_updates = static_cast<int>(diagnostics.size());
  for (const UpdateDiagnostics& d : diagnostics) {
    m.wall_time_mean_ms += d.wall_time_ms;
    m.wall_time_max_ms = std::max(m.wall_time_max_ms, d.wall_time_ms);
  }
  if (!diagnostics.empty()) m.wall_time_mean_ms /= static_cast<double>(diagnostics.size());
  return m;
}

StatusMetrics ComputeStatusMetrics(const std::vector<StatusSample>& samples, const std::vector<double>& event_stamps_s) {
  StatusMetrics m;
  m.num_updates = static_cast<int>(samples.size());
  if (samples.empty()) return m;
  int counts[3] = {0, 0, 0};
  int run = 0;
  const std::optional<double> event_s =
      event_stamps_s.empty() ? std::nullopt : std::optional<double>(event_stamps_s.front());
  int updates_since_event = 0;
  for (const StatusSample& s : samples) {
    m.per_update.push_back(s.status);
    ++counts[static_cast<int>(s.status)];
    const bool tracking = s.status == EstimateStatus::kTracking;
    const bool lost = s.status == EstimateStatus::kLost;
    if (lost && m.first_lost_update < 0) m.first_lost_update = s.update_index;
    if (tracking && m.first_tracking_update < 0) {
      m.first_tracking_update = s.update_index;
      m.first_tracking_s = s.stamp_s;
    }
    run = tracking ? run + 1 : 0;
    m.longest_tracking_updates = std::max(m.longest_tracking_updates, run);
    if (tracking && run == 1) m.tracking_from_update = s.update_index;
    if (event_s && s.stamp_s >= *event_s && m.lost_after_event_updates < 0) {
      ++updates_since_event;
      if (lost) {
        m.lost_after_event_updates = updates_since_event;
        m.lost_after_event_s = s.stamp_s - *event_s;
      }
    }
  }
  const double n = static_cast<double>(samples.size());
  m.share_tracking = counts[static_cast<int>(EstimateStatus::kTracking)] / n;
  m.share_uncertain = counts[static_cast<int>(EstimateStatus::kUncertain)] / n;
  m.share_lost = counts[static_cast<int>(EstimateStatus::kLost)] / n;
  m.final_status = samples.back().status;
  if (samples.back().status != EstimateStatus::kTracking) m.tracking_from_update = -1;
  return m;
}

}  // namespace simloc
