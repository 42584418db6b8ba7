// Metrics: error statistics of time-aligned estimates, convergence rate R, the COAG success test and the
// converged-after update on hand-made trajectories.
#include "localizer/evaluation/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localizer/common/pose.h"

namespace simloc {
namespace {

std::vector<StampedPose> StraightTruth() {
  std::vector<StampedPose> truth;
  for (int i = 0; i <= 10; ++i) truth.push_back({static_cast<double>(i), MakePose(i, 0, 0, 0, 0, 0)});
  return truth;
}

TEST(MetricsTest, InterpolatesGroundTruth) {
  const auto truth = StraightTruth();
  const auto mid = InterpolatePose(truth, 2.25);
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->translation().x(), 2.25, 1e-12);
  EXPECT_FALSE(InterpolatePose(truth, 11.0).has_value());
}

TEST(MetricsTest, ErrorsOfAConstantOffset) {
  const auto truth = StraightTruth();
  std::vector<StampedPose> estimates;
  for (int i = 0; i <= 10; ++i) estimates.push_back({i + 0.5, MakePose(i + 0.5, 0.3, 0, 0, 0, DegToRad(2))});
  estimates.pop_back();  // t = 10.5 lies outside the ground truth
  const LocalizationMetrics m = ComputeMetrics(truth, estimates, {}, {});
  EXPECT_EQ(m.num_estimates, 10);
  EXPECT_NEAR(m.position_error_mean_m, 0.3, 1e-9);
  EXPECT_NEAR(m.position_error_max_m, 0.3, 1e-9);
  EXPECT_NEAR(m.yaw_error_mean_rad, DegToRad(2), 1e-9);
  EXPECT_EQ(m.converged_after_update, 0);
}

TEST(MetricsTest, ConvergenceRateAndCoagSuccess) {
  const auto truth = StraightTruth();
  std::vector<ParticleSnapshot> snaps;
  std::vector<UpdateDiagnostics> diags;
  for (int u = 0; u < 5; ++u) {
    ParticleSnapshot s;
    s.stamp_s = u;
    s.update_index = u;
    s.resampled = true;
    // u of 4 particles within 1 m of the truth at (u, 0, 0).
    for (int k = 0; k < 4; ++k)
      s.positions_m.emplace_back(static_cast<float>(u + (k < u ? 0.5 : 5.0)), 0.f, 0.f);
    snaps.push_back(s);
    UpdateDiagnostics d;
    d.stamp_s = u;
    d.update_index = u;
    d.wall_time_ms = 2.0 * u;
    diags.push_back(d);
  }
  std::vector<StampedPose> estimates = {{0.0, MakePose(5, 0, 0, 0, 0, 0)}, {2.5, MakePose(2.5, 0, 0, 0, 0, 0)},
                                        {3.0, MakePose(3.2, 0, 0, 0, 0, 0)}, {4.0, MakePose(4, 0.1, 0, 0, 0, 0)}};
  MetricsParams params;
  LocalizationMetrics m = ComputeMetrics(truth, estimates, snaps, diags, params);
  ASSERT_EQ(m.convergence_rate.size(), 5u);
  EXPECT_DOUBLE_EQ(m.convergence_rate[1], 0.25);
  EXPECT_DOUBLE_EQ(m.convergence_rate[4], 1.0);
  EXPECT_TRUE(m.global_success);
  EXPECT_EQ(m.success_update, 4);
  EXPECT_EQ(m.converged_after_update, 1);  // the first update after the bad estimate at t = 0
  EXPECT_NEAR(m.position_error_mean_converged_m, (0.0 + 0.2 + 0.1) / 3, 1e-9);
  EXPECT_NEAR(m.wall_time_mean_ms, 4.0, 1e-12);
  EXPECT_NEAR(m.wall_time_max_ms, 8.0, 1e-12);
  // Too slow for the budget: R reaches 1 only after the 5th resampling step.
  params.success_within_resampling_steps = 4;
  m = ComputeMetrics(truth, estimates, snaps, diags, params);
  EXPECT_FALSE(m.global_success);
}

TEST(MetricsTest, NeverConvergedWhenTheFinalEstimateIsOff) {
  const auto truth = StraightTruth();
  const std::vector<StampedPose> estimates = {{1.0, MakePose(1, 0, 0, 0, 0, 0)}, {2.0, MakePose(5, 0, 0, 0, 0, 0)}};
  EXPECT_EQ(ComputeMetrics(truth, estimates, {}, {}).converged_after_update, -1);
}

}  // namespace
}  // namespace simloc
