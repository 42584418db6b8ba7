// Per-event lost / recovery times and errors.
#include "localizer/evaluation/event_metrics.h"

#include <algorithm>
#include <limits>

namespace simloc {
namespace {

double MeanError(const LocalizationMetrics& m, double lo_s, double hi_s, int* count) {
  const std::size_t n = std::min(m.estimate_stamps_s.size(), m.position_error_m.size());
  double sum = 0.0;
  int k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (m.estimate_stamps_s[i] < lo_s || m.estimate_stamps_s[i] >= hi_s) continue;
    sum += m.position_error_m[i];
    ++k;
  }
  if (count) *count = k;
  return k > 0 ? sum / k : std::numeric_limits<double>::quiet_NaN();
}

// Seconds from from_s to the first sample in [from_s, to_s) from which every later one in it passes `ok`.
template <typename Stamp, typename Ok>
double SettledAfter(std::size_t n, Stamp stamp, Ok ok, double from_s, double to_s) {
  double first_s = -1.0;  // -1: no settled run (yet)
  bool have = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = stamp(i);
    if (t < from_s || t >= to_s) continue;
    if (ok(i)) {
      if (!have) first_s = t;
      have = true;
    } else {
      have = false;
    }
  }
  return have ? std::max(0.0, first_s - from_s) : -1.0;
}

}  // namespace

std::vector<EventMetrics> ComputeEventMetrics(const std::vector<EventSpan>& events, const LocalizationMetrics& est,
                                              const LocalizationMetrics& odometry,
                                              const std::vector<StatusSample>& statuses, double run_end_s,
                                              const EventMetricsParams& params) {
  std::vector<EventMetrics> out;
  for (std::size_t k = 0; k < events.size(); ++k) {
    const EventSpan& e = events[k];
    EventMetrics m;
    m.kind = e.kind;
    m.at_s = e.at_s;
    m.end_s = e.at_s + e.duration_s;
    m.during_end_s = e.duration_s > 0 ? m.end_s : e.at_s + params.instant_window_s;
    m.next_s = k + 1 < events.size() ? std::max(events[k + 1].at_s, e.at_s) : run_end_s;
    m.during_end_s = std::min(m.during_end_s, std::max(m.next_s, m.end_s));
    for (const StatusSample& s : statuses) {
      if (s.stamp_s < e.at_s || s.stamp_s >= m.next_s) continue;
      if (s.status == EstimateStatus::kLost) {
        m.lost_after_s = s.stamp_s - e.at_s;
        break;
      }
    }
    const std::size_t n = std::min(est.estimate_stamps_s.size(), est.position_error_m.size());
    m.recovered_after_s = SettledAfter(
        n, [&](std::size_t i) { return est.estimate_stamps_s[i]; },
        [&](std::size_t i) { return est.position_error_m[i] <= params.recovery_radius_m; }, m.end_s,
        std::max(m.next_s, m.end_s));
    m.tracking_after_s = SettledAfter(
        statuses.size(), [&](std::size_t i) { return statuses[i].stamp_s; },
        [&](std::size_t i) { return statuses[i].status == EstimateStatus::kTracking; }, m.end_s,
        std::max(m.next_s, m.end_s));
    m.error_during_mean_m = MeanError(est, e.at_s, m.during_end_s, &m.estimates_during);
    m.error_after_mean_m = MeanError(est, m.during_end_s, m.next_s, &m.estimates_after);
    m.odometry_error_during_mean_m = MeanError(odometry, e.at_s, m.during_end_s, nullptr);
    m.odometry_error_after_mean_m = MeanError(odometry, m.during_end_s, m.next_s, nullptr);
    out.push_back(m);
  }
  return out;
}

}  // namespace simloc
