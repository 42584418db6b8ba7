// metrics.json and timing.json through nlohmann-json.
#include "sim/evaluation/metrics_json.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "localizer/common/pose.h"

namespace simloc::sim {
namespace {

// Rounded to 1e-6 so that the last bits of a floating-point sum never make two equal runs differ in text.
double Round(double v) { return std::round(v * 1e6) / 1e6; }

// The localizer's own status over the run (docs/localizer.md, "Health signal"); -1 means never.
nlohmann::json StatusJson(const StatusMetrics& st) {
  return {{"share", {{"tracking", Round(st.share_tracking)}, {"uncertain", Round(st.share_uncertain)},
                     {"lost", Round(st.share_lost)}}},
          {"final", st.final_status ? nlohmann::json(EstimateStatusName(*st.final_status)) : nlohmann::json(nullptr)},
          {"first_lost_update", st.first_lost_update},
          {"first_tracking_update", st.first_tracking_update},
          {"first_tracking_s", Round(st.first_tracking_s)},
          {"lost_after_event_updates", st.lost_after_event_updates},
          {"lost_after_event_s", Round(st.lost_after_event_s)},
          {"longest_tracking_updates", st.longest_tracking_updates},
          {"tracking_from_update", st.tracking_from_update}};
}

// -1 (never) and NaN (no samples) stay as they are in text: -1 and null.
nlohmann::json Seconds(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(Round(v)); }

// Per event (issue 14): lost / recovery times and errors during and after it (docs/reliability.md).
nlohmann::json EventsJson(const std::vector<EventMetrics>& events) {
  nlohmann::json out = nlohmann::json::array();
  for (const EventMetrics& e : events) {
    const bool after = e.next_s > e.end_s;  // a stretch after the event to recover in
    out.push_back({{"kind", e.kind},
                   {"at_s", Round(e.at_s)},
                   {"end_s", Round(e.end_s)},
                   {"during_s", {Round(e.at_s), Round(e.during_end_s)}},
                   {"after_s", {Round(e.during_end_s), Round(e.next_s)}},
                   {"lost_after_s", Round(e.lost_after_s)},
                   {"recovered_after_s", after ? nlohmann::json(Round(e.recovered_after_s)) : nlohmann::json(nullptr)},
                   {"tracking_after_s", after ? nlohmann::json(Round(e.tracking_after_s)) : nlohmann::json(nullptr)},
                   {"position_error_during_mean_m", Seconds(e.error_during_mean_m)},
                   {"position_error_after_mean_m", Seconds(e.error_after_mean_m)},
                   {"odometry_error_during_mean_m", Seconds(e.odometry_error_during_mean_m)},
                   {"odometry_error_after_mean_m", Seconds(e.odometry_error_after_mean_m)},
                   {"estimates_during", e.estimates_during},
                   {"estimates_after", e.estimates_after}});
  }
  return out;
}

nlohmann::json PerUpdateJson(const LocalizationMetrics& m, const std::vector<UpdateDiagnostics>& diagnostics) {
  nlohmann::json per_update = nlohmann::json::array();
  for (std::size_t i = 0; i < diagnostics.size(); ++i) {
    const UpdateDiagnostics& d = diagnostics[i];
    nlohmann::json u = {{"update", d.update_index},
                        {"stamp_s", Round(d.stamp_s)},
                        {"particles", d.num_particles},
                        {"ess", Round(d.effective_sample_size)},
                        {"entropy", Round(d.weight_entropy)},
                        {"resampled", d.resampled},
                        {"converged_model", d.converged_model}};
    if (d.particles_injected) u["injected"] = *d.particles_injected;  // Mixture MCL / place recognition
    if (d.recovery_search && *d.recovery_search) u["recovery_search"] = true;  // MCL `recovery`
    if (i < m.convergence_rate.size()) u["convergence_rate"] = Round(m.convergence_rate[i]);
    if (i < m.status.per_update.size()) u["status"] = EstimateStatusName(m.status.per_update[i]);
    if (d.tilt_chosen_rad) {  // active sensing: the tilt asked for next and every action's gain
      u["tilt_chosen_deg"] = Round(RadToDeg(*d.tilt_chosen_rad));
      if (d.expected_information_gain) u["gain_nats"] = Round(*d.expected_information_gain);
      if (d.prior_entropy_nats) u["prior_entropy_nats"] = Round(*d.prior_entropy_nats);
      nlohmann::json gains = nlohmann::json::array();
      for (double g : d.action_gains_nats) gains.push_back(Round(g));
      u["gains_nats"] = gains;
    }
    per_update.push_back(u);
  }
  return per_update;
}

}  // namespace

std::string MetricsJsonText(const LocalizationMetrics& m, const std::vector<UpdateDiagnostics>& diagnostics,
                            const MetricsRunInfo& info, const std::vector<ExpectationResult>& expectations) {
  nlohmann::json j = {
      {"estimates", m.num_estimates},
      {"updates", m.num_updates},
      {"position_error_m",
       {{"mean", Round(m.position_error_mean_m)}, {"rms", Round(m.position_error_rms_m)},
        {"max", Round(m.position_error_max_m)}, {"final", Round(m.position_error_final_m)},
        {"mean_converged", Round(m.position_error_mean_converged_m)}}},
      {"yaw_error_deg",
       {{"mean", Round(RadToDeg(m.yaw_error_mean_rad))}, {"rms", Round(RadToDeg(m.yaw_error_rms_rad))},
        {"max", Round(RadToDeg(m.yaw_error_max_rad))}, {"final", Round(RadToDeg(m.yaw_error_final_rad))},
        {"mean_converged", Round(RadToDeg(m.yaw_error_mean_converged_rad))}}},
      {"converged_after_update", m.converged_after_update},
      {"global_success", m.global_success},
      {"success_update", m.success_update},
      {"convergence_rate_final", m.convergence_rate.empty() ? 0.0 : Round(m.convergence_rate.back())},
      {"status", StatusJson(m.status)},
      {"per_update", PerUpdateJson(m, diagnostics)}};
  // Active sensing: the action set (once) and how often each tilt was chosen.
  for (const UpdateDiagnostics& d : diagnostics) {
    if (!d.tilt_chosen_rad) continue;
    if (!j.contains("active")) {
      nlohmann::json tilts = nlohmann::json::array();
      for (double t : d.action_tilts_rad) tilts.push_back(Round(RadToDeg(t)));
      j["active"] = {{"tilts_deg", tilts},
                     {"tilt_sign", "positive tilts the beam plane down"},
                     {"chosen_counts", std::vector<int>(d.action_tilts_rad.size(), 0)}};
    }
    for (std::size_t a = 0; a < d.action_tilts_rad.size(); ++a)
      if (d.action_tilts_rad[a] == *d.tilt_chosen_rad)
        j["active"]["chosen_counts"][a] = j["active"]["chosen_counts"][a].get<int>() + 1;
  }
  j["convergence_rate_from_subsampled_snapshots"] = info.convergence_rate_from_subsampled_snapshots;
  if (!info.events.empty()) j["events"] = EventsJson(info.events);
  if (info.nonfinite_estimates > 0) j["nonfinite_estimates"] = info.nonfinite_estimates;
  j["map"] = {{"kind", info.map_kind},
              {"file", info.map.file.string()},
              {"build_kind", info.map.kind},
              {"build_source", info.map.source},
              {"cell_m", info.map.cell_m}};
  if (!info.map.world_file.empty()) j["map"]["build_world"] = info.map.world_file.stem().string();
  j["particles"] = info.particles;
  j["init"] = info.global_init ? "global" : "tracking";
  nlohmann::json expect = nlohmann::json::array();
  for (const ExpectationResult& r : expectations) expect.push_back({{"name", r.name}, {"ok", r.ok}, {"message", r.message}});
  j["expectations"] = expect;
  return j.dump(2) + "\n";
}

std::string TimingJsonText(const LocalizationMetrics& m, int particles, int beams_per_update,
                           const std::vector<UpdateDiagnostics>* diagnostics, const MemorySamples* memory) {
  nlohmann::json timing = {{"update_wall_time_mean_ms", m.wall_time_mean_ms},
                                 {"update_wall_time_max_ms", m.wall_time_max_ms},
                                 {"updates", m.num_updates},
                                 {"particles", particles},
                                 {"beams_per_update", beams_per_update}};
  // Wall clock and process CPU time per update (a loaded machine stretches the wall time, not the CPU time),
  // with medians beside the means.
  if (diagnostics && !diagnostics->empty()) {
    std::vector<double> wall, cpu;
    for (const UpdateDiagnostics& d : *diagnostics) {
      wall.push_back(d.wall_time_ms);
      cpu.push_back(d.cpu_time_ms);
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t mid = v.size() / 2;
      return v.size() % 2 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
    };
    double cpu_sum = 0.0;
    for (double c : cpu) cpu_sum += c;
    timing["update_wall_time_median_ms"] = median(wall);
    timing["update_cpu_time_mean_ms"] = cpu_sum / static_cast<double>(cpu.size());
    timing["update_cpu_time_median_ms"] = median(cpu);
    timing["update_cpu_time_max_ms"] = *std::max_element(cpu.begin(), cpu.end());
  }
  // Active sensing: the wall time of each decision (not in metrics.json, which must be byte-identical).
  std::vector<double> decision_ms;
  if (diagnostics)
    for (const UpdateDiagnostics& d : *diagnostics)
      if (d.decision_ms) decision_ms.push_back(*d.decision_ms);
  if (!decision_ms.empty()) {
    std::vector<double> sorted = decision_ms;
    std::sort(sorted.begin(), sorted.end());
    timing["active_decisions"] = decision_ms.size();
    timing["active_decision_ms_median"] = sorted[sorted.size() / 2];
    timing["active_decision_ms_max"] = sorted.back();
  }
  if (memory && !memory->samples().empty()) {
    nlohmann::json samples = nlohmann::json::array();
    for (const MemorySample& m : memory->samples())
      samples.push_back({Round(m.stamp_s), Round(m.rss_bytes / 1e6), Round(m.recorded_bytes / 1e6)});
    auto number = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(Round(v)); };
    timing["memory"] = {{"samples_columns", {"sim_time_s", "rss_mb", "recorded_mb"}},
                        {"samples", samples},
                        {"rss_growth_second_half_mb", number(memory->RssGrowthSecondHalfMb())},
                        {"unexplained_growth_second_half_mb", number(memory->UnexplainedGrowthSecondHalfMb())}};
  }
  return timing.dump(2) + "\n";
}

}  // namespace simloc::sim
