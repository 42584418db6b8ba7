// metrics.json and timing.json text: values rounded to 1e-6, yaw in degrees, the run's setup and the
// expectations recorded, and timing.json apart.
#include "sim/evaluation/metrics_json.h"

#include <gtest/gtest.h>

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
