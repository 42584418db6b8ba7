// Metrics: error statistics of time-aligned estimates, convergence rate R, the COAG success test and the
// converged-after update on hand-made trajectories; the status (health) metrics on hand-made status sequences.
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

// One sample per update at 0.5 s spacing from update 0; statuses by letter: t tracking, u uncertain, l lost.
std::vector<StatusSample> Statuses(const std::string& letters) {
  std::vector<StatusSample> out;
  for (std::size_t i = 0; i < letters.size(); ++i) {
    const EstimateStatus s = letters[i] == 't'   ? EstimateStatus::kTracking
                             : letters[i] == 'u' ? EstimateStatus::kUncertain
                                                 : EstimateStatus::kLost;
    out.push_back({0.5 * static_cast<double>(i), static_cast<int>(i), s});
  }
  return out;
}

TEST(StatusMetricsTest, SharesFinalStatusAndStretches) {
  //                                          0123456789
  const StatusMetrics m = ComputeStatusMetrics(Statuses("uuttttultt"), {});
  EXPECT_EQ(m.num_updates, 10);
  EXPECT_DOUBLE_EQ(m.share_tracking, 0.6);
  EXPECT_DOUBLE_EQ(m.share_uncertain, 0.3);
  EXPECT_DOUBLE_EQ(m.share_lost, 0.1);
  ASSERT_TRUE(m.final_status.has_value());
  EXPECT_EQ(*m.final_status, EstimateStatus::kTracking);
  EXPECT_EQ(m.first_tracking_update, 2);
  EXPECT_DOUBLE_EQ(m.first_tracking_s, 1.0);
  EXPECT_EQ(m.first_lost_update, 7);
  EXPECT_EQ(m.longest_tracking_updates, 4);  // updates 2-5, not the last two
  EXPECT_EQ(m.tracking_from_update, 8);      // the last stretch, which lasts to the end
  EXPECT_EQ(m.lost_after_event_updates, -1);  // no event
  EXPECT_EQ(m.per_update.size(), 10u);
  EXPECT_EQ(m.per_update[6], EstimateStatus::kUncertain);
}

TEST(StatusMetricsTest, TrackingFromIsNeverWhenTheRunEndsOtherwise) {
  const StatusMetrics m = ComputeStatusMetrics(Statuses("ttttu"), {});
  EXPECT_EQ(m.tracking_from_update, -1);
  EXPECT_EQ(m.longest_tracking_updates, 4);
  EXPECT_EQ(*m.final_status, EstimateStatus::kUncertain);
  const StatusMetrics all = ComputeStatusMetrics(Statuses("tttt"), {});
  EXPECT_EQ(all.tracking_from_update, 0);
  EXPECT_EQ(all.first_lost_update, -1);
  EXPECT_DOUBLE_EQ(all.share_tracking, 1.0);
}

TEST(StatusMetricsTest, LostAfterTheFirstEventCountsFromTheEvent) {
  // A `lost` before the event does not count; the event is at 2.2 s, between updates 4 (2.0 s) and 5 (2.5 s).
  //                                          012345678
  const StatusMetrics m = ComputeStatusMetrics(Statuses("tltttutll"), {2.2, 3.9});
  EXPECT_EQ(m.first_lost_update, 1);
  EXPECT_EQ(m.lost_after_event_updates, 3);  // updates 5, 6, 7: the third after the event said lost
  EXPECT_DOUBLE_EQ(m.lost_after_event_s, 3.5 - 2.2);
  const StatusMetrics never = ComputeStatusMetrics(Statuses("tlttt"), {1.0});
  EXPECT_EQ(never.lost_after_event_updates, -1);
  EXPECT_DOUBLE_EQ(never.lost_after_event_s, -1.0);
  // An update exactly at the event's stamp is after it.
  EXPECT_EQ(ComputeStatusMetrics(Statuses("ttl"), {1.0}).lost_after_event_updates, 1);
}

TEST(StatusMetricsTest, EmptyRunHasNoStatus) {
  const StatusMetrics m = ComputeStatusMetrics({}, {1.0});
  EXPECT_EQ(m.num_updates, 0);
  EXPECT_FALSE(m.final_status.has_value());
  EXPECT_EQ(m.share_tracking + m.share_uncertain + m.share_lost, 0.0);
  EXPECT_EQ(m.tracking_from_update, -1);
}

}  // namespace
}  // namespace simloc
