// Expectation checks against localization metrics, with messages that say the miss.
#include "sim/evaluation/expectation_checks.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/evaluation/internal/format_fixed.h"

namespace simloc::sim {

using internal::Fixed;

double RecoveredWithinS(const LocalizationMetrics& m, double after_s, double radius_m) {
  const std::size_t n = std::min(m.estimate_stamps_s.size(), m.position_error_m.size());
  std::optional<std::size_t> from;  // first index of the final run of estimates within the radius
  for (std::size_t i = 0; i < n; ++i) {
    if (m.estimate_stamps_s[i] < after_s) continue;
    if (m.position_error_m[i] <= radius_m) {
      if (!from) from = i;
    } else {
      from.reset();
    }
  }
  return from ? std::max(0.0, m.estimate_stamps_s[*from] - after_s) : -1.0;
}

double LastEventEndS(const Scenario& scenario) {
  double end_s = 0.0;
  for (const ScenarioEvent& e : scenario.events)
    if (e.at_s < scenario.duration_s) end_s = std::max(end_s, e.at_s + e.duration_s);  // not past a --duration
  return end_s;
}

std::optional<ExpectationResult> RouteCompletedCheck(const Scenario& s, bool route_done, double route_progress_m) {
  const bool has_route = s.controller.kind != ControllerSpec::Kind::kVelocityScript;
  std::optional<bool> wanted;
  std::string where;
  if (s.expect_section && s.expect_section->Has("route_completed")) {
    const YamlReader e = s.expect_section->Child("route_completed");
    wanted = e.Get<bool>("equals");
    where = " [" + e.file() + ":" + std::to_string(e.line()) + "]";
    if (!has_route && *wanted) e.Fail("equals", "a velocity_script has no route to complete");
  } else if (has_route && !s.controller.route.loop) {
    wanted = true;
    where = " [default for a route that ends]";
  }
  if (!wanted) return std::nullopt;
  ExpectationResult r;
  r.name = std::string("route_completed == ") + (*wanted ? "true" : "false");
  r.ok = route_done == *wanted;
  std::ostringstream msg;
  msg << std::setprecision(4) << "measured " << (route_done ? "true" : "false") << " (" << route_progress_m
      << " m driven" << (route_done ? "" : ", duration_s ended first") << ")" << where;
  r.message = msg.str();
  return r;
}

double ExpectationMetricValue(const std::string& metric, const LocalizationMetrics& m, const RunFacts& facts) {
  if (metric == "position_error_mean_m") return m.position_error_mean_m;
  if (metric == "position_error_rms_m") return m.position_error_rms_m;
  if (metric == "position_error_max_m") return m.position_error_max_m;
  if (metric == "position_error_final_m") return m.position_error_final_m;
  if (metric == "position_error_mean_converged_m") return m.position_error_mean_converged_m;
  if (metric == "yaw_error_mean_deg") return RadToDeg(m.yaw_error_mean_rad);
  if (metric == "yaw_error_rms_deg") return RadToDeg(m.yaw_error_rms_rad);
  if (metric == "yaw_error_max_deg") return RadToDeg(m.yaw_error_max_rad);
  if (metric == "yaw_error_final_deg") return RadToDeg(m.yaw_error_final_rad);
  if (metric == "yaw_error_mean_converged_deg") return RadToDeg(m.yaw_error_mean_converged_rad);
  // Never converged counts as infinitely many updates.
  if (metric == "converged_within_updates")
    return m.converged_after_update < 0 ? std::numeric_limits<double>::infinity() : m.converged_after_update;
  if (metric == "convergence_rate_final") return m.convergence_rate.empty() ? 0.0 : m.convergence_rate.back();
  if (metric == "global_success") return m.global_success ? 1.0 : 0.0;
  if (metric == "updates") return m.num_updates;
  if (metric == "update_wall_time_mean_ms") return m.wall_time_mean_ms;
  // Health (the localizer's own status). "Never" counts as infinitely many updates or seconds.
  const StatusMetrics& st = m.status;
  auto never_is_inf = [](double v) { return v < 0 ? std::numeric_limits<double>::infinity() : v; };
  if (metric == "status_share_tracking") return st.share_tracking;
  if (metric == "status_share_uncertain") return st.share_uncertain;
  if (metric == "status_share_lost") return st.share_lost;
  if (metric == "final_status_tracking") return st.final_status == EstimateStatus::kTracking ? 1.0 : 0.0;
  if (metric == "final_status_uncertain") return st.final_status == EstimateStatus::kUncertain ? 1.0 : 0.0;
  if (metric == "final_status_lost") return st.final_status == EstimateStatus::kLost ? 1.0 : 0.0;
  if (metric == "lost_within_updates") return never_is_inf(st.first_lost_update);
  if (metric == "first_tracking_update") return never_is_inf(st.first_tracking_update);
  if (metric == "first_tracking_s") return never_is_inf(st.first_tracking_s);
  if (metric == "lost_after_event_updates") return never_is_inf(st.lost_after_event_updates);
  if (metric == "lost_after_event_s") return never_is_inf(st.lost_after_event_s);
  if (metric == "tracking_longest_updates") return st.longest_tracking_updates;
  if (metric == "tracking_from_update") return never_is_inf(st.tracking_from_update);
  if (metric == "recovered_within_s") return never_is_inf(RecoveredWithinS(m, facts.last_event_end_s));
  if (metric == "odometry_position_error_mean_m") return never_is_inf(facts.odometry_position_error_mean_m);
  if (metric == "position_error_mean_over_odometry") {
    if (!(facts.odometry_position_error_mean_m > 0)) return std::numeric_limits<double>::infinity();
    return m.position_error_mean_m / facts.odometry_position_error_mean_m;
  }
  if (metric == "nonfinite_estimates") return facts.nonfinite_estimates;
  if (metric == "memory_growth_second_half_mb")
    return std::isnan(facts.memory_growth_second_half_mb) ? std::numeric_limits<double>::infinity()
                                                           : facts.memory_growth_second_half_mb;
  if (metric == "event_recovered_within_s") return never_is_inf(facts.event_recovered_after_s_max);
  throw InputError("", 0, metric, "unknown metric");
}

std::vector<ExpectationResult> EvaluateExpectations(const std::vector<Expectation>& expectations,
                                                    const LocalizationMetrics& m, const RunFacts& facts) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : expectations) {
    if (e.metric == "route_completed") continue;  // RouteCompletedCheck
    const double v = ExpectationMetricValue(e.metric, m, facts);
    ExpectationResult r;
    std::ostringstream msg;
    msg << std::setprecision(4);
    if (e.op == Expectation::Op::kEquals) {
      const bool value = v != 0.0;
      r.name = e.metric + " == " + (e.equals_value ? "true" : "false");
      r.ok = value == e.equals_value;
      msg << "measured " << (value ? "true" : "false");
      if (e.metric == "global_success")
        msg << " (R = 1.0 " << (value ? "at update " + std::to_string(m.success_update) : "never reached")
            << " within 15 resampling steps; final R " << (m.convergence_rate.empty() ? 0.0 : m.convergence_rate.back())
            << ")";
    } else {
      const bool is_max = e.op == Expectation::Op::kMax;
      r.name = e.metric + (is_max ? " <= " : " >= ") + Fixed(e.value, 4);
      r.ok = is_max ? v <= e.value : v >= e.value;
      msg << "measured " << v;
      if (!r.ok) {
        const double miss = std::abs(v - e.value);
        msg << ", " << (is_max ? "above" : "below") << " the limit by " << miss;
        if (e.value != 0.0 && std::isfinite(miss)) msg << " (" << std::setprecision(3) << 100.0 * miss / std::abs(e.value) << " %)";
      }
    }
    msg << " [" << e.file << ":" << e.line << "]";
    r.message = msg.str();
    results.push_back(r);
  }
  return results;
}

}  // namespace simloc::sim
