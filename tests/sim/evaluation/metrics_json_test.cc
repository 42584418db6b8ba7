// metrics.json and timing.json text: values rounded to 1e-6, yaw in degrees, the run's setup and the
// expectations recorded, and timing.json apart.
#include "sim/evaluation/metrics_json.h"

#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "localizer/common/pose.h"

namespace simloc::sim {
namespace {

TEST(MetricsJsonTest, RoundsAndRecordsTheSetupAndExpectations) {
  LocalizationMetrics m;
  m.num_estimates = 7;
  m.num_updates = 2;
  m.position_error_mean_m = 0.123456789;
  m.yaw_error_mean_rad = DegToRad(2.0);
  m.convergence_rate = {0.25, 1.0};
  m.wall_time_mean_ms = 3.5;  // a wall time: never in metrics.json
  std::vector<UpdateDiagnostics> diagnostics(2);
  diagnostics[1].update_index = 1;
  diagnostics[1].num_particles = 100;
  diagnostics[1].resampled = true;
  MetricsRunInfo info;
  info.map_kind = "mls";
  info.map.cell_m = 0.2;
  info.particles = 100;
  info.global_init = true;
  const std::vector<ExpectationResult> expectations = {{"updates >= 1.0000", true, "measured 2", 0.0}};

  const std::string text = MetricsJsonText(m, diagnostics, info, expectations);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_DOUBLE_EQ(j["position_error_m"]["mean"].get<double>(), 0.123457);
  EXPECT_DOUBLE_EQ(j["yaw_error_deg"]["mean"].get<double>(), 2.0);
  EXPECT_EQ(j["updates"].get<int>(), 2);
  EXPECT_EQ(j["init"], "global");
  EXPECT_EQ(j["particles"].get<int>(), 100);
  EXPECT_EQ(j["map"]["kind"], "mls");
  EXPECT_DOUBLE_EQ(j["map"]["cell_m"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["convergence_rate_final"].get<double>(), 1.0);
  ASSERT_EQ(j["per_update"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["per_update"][0]["convergence_rate"].get<double>(), 0.25);
  EXPECT_TRUE(j["per_update"][1]["resampled"].get<bool>());
  ASSERT_EQ(j["expectations"].size(), 1u);
  EXPECT_EQ(j["expectations"][0]["message"], "measured 2");
  EXPECT_EQ(text.find("wall_time"), std::string::npos);
  // The same input gives the same bytes.
  EXPECT_EQ(text, MetricsJsonText(m, diagnostics, info, expectations));

  const nlohmann::json t = nlohmann::json::parse(TimingJsonText(m, 100, 60));
  EXPECT_DOUBLE_EQ(t["update_wall_time_mean_ms"].get<double>(), 3.5);
  EXPECT_EQ(t["beams_per_update"].get<int>(), 60);
  EXPECT_FALSE(t.contains("update_cpu_time_mean_ms"));  // no diagnostics given
}

TEST(MetricsJsonTest, EventsAndNonFiniteEstimatesOnlyWhenThereAreAny) {
  LocalizationMetrics m;
  MetricsRunInfo info;
  const nlohmann::json none = nlohmann::json::parse(MetricsJsonText(m, {}, info, {}));
  EXPECT_FALSE(none.contains("events"));
  EXPECT_FALSE(none.contains("nonfinite_estimates"));
  EventMetrics kidnap;
  kidnap.kind = "teleport";
  kidnap.at_s = 20;
  kidnap.end_s = 20;
  kidnap.during_end_s = 25;
  kidnap.next_s = 80;
  kidnap.lost_after_s = 1.2345678;
  kidnap.recovered_after_s = 14.5;
  kidnap.tracking_after_s = -1;
  kidnap.error_during_mean_m = 5.5;
  kidnap.error_after_mean_m = std::numeric_limits<double>::quiet_NaN();
  EventMetrics outage = kidnap;  // a window that lasts to the run's end: nothing after it to recover in
  outage.kind = "laser_outage";
  outage.end_s = 80;
  info.events = {kidnap, outage};
  info.nonfinite_estimates = 3;
  const nlohmann::json j = nlohmann::json::parse(MetricsJsonText(m, {}, info, {}));
  ASSERT_EQ(j["events"].size(), 2u);
  const nlohmann::json& e = j["events"][0];
  EXPECT_EQ(e["kind"], "teleport");
  EXPECT_DOUBLE_EQ(e["lost_after_s"].get<double>(), 1.234568);
  EXPECT_DOUBLE_EQ(e["recovered_after_s"].get<double>(), 14.5);
  EXPECT_DOUBLE_EQ(e["tracking_after_s"].get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(e["during_s"][1].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(e["position_error_during_mean_m"].get<double>(), 5.5);
  EXPECT_TRUE(e["position_error_after_mean_m"].is_null());
  EXPECT_TRUE(j["events"][1]["recovered_after_s"].is_null());
  EXPECT_EQ(j["nonfinite_estimates"].get<int>(), 3);
}

TEST(MetricsJsonTest, TimingCarriesMemorySamples) {
  LocalizationMetrics m;
  MemorySamples memory(60.0);
  memory.Add({0.0, 100'000'000, 0});
  memory.Add({60.0, 110'000'000, 4'000'000});
  memory.Add({120.0, 130'000'000, 8'000'000});
  const nlohmann::json t = nlohmann::json::parse(TimingJsonText(m, 100, 60, nullptr, &memory));
  ASSERT_EQ(t["memory"]["samples"].size(), 3u);
  EXPECT_DOUBLE_EQ(t["memory"]["samples"][2][1].get<double>(), 130.0);
  EXPECT_DOUBLE_EQ(t["memory"]["rss_growth_second_half_mb"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(t["memory"]["unexplained_growth_second_half_mb"].get<double>(), 16.0);
  EXPECT_FALSE(nlohmann::json::parse(TimingJsonText(m, 100, 60)).contains("memory"));
}

TEST(MetricsJsonTest, TimingCarriesWallAndCpuTimePerUpdate) {
  LocalizationMetrics m;
  std::vector<UpdateDiagnostics> diagnostics(3);
  const double wall[] = {4.0, 2.0, 9.0}, cpu[] = {7.0, 3.0, 5.0};
  for (int k = 0; k < 3; ++k) diagnostics[k].wall_time_ms = wall[k], diagnostics[k].cpu_time_ms = cpu[k];
  const nlohmann::json t = nlohmann::json::parse(TimingJsonText(m, 100, 60, &diagnostics));
  EXPECT_DOUBLE_EQ(t["update_wall_time_median_ms"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(t["update_cpu_time_mean_ms"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(t["update_cpu_time_median_ms"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(t["update_cpu_time_max_ms"].get<double>(), 7.0);
  // CPU times stay out of metrics.json, which must be byte-identical for a seed.
  MetricsRunInfo info;
  EXPECT_EQ(MetricsJsonText(m, diagnostics, info, {}).find("cpu_time"), std::string::npos);
}

}  // namespace
}  // namespace simloc::sim
