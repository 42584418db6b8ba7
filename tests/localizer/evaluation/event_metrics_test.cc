// ComputeEventMetrics: lost and recovery times, and the errors during and after each event, on hand-made
// error series and status samples.
#include "localizer/evaluation/event_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace simloc {
namespace {

// Estimates every 0.5 s from 0 to 40 s with error err(t).
template <typename F>
LocalizationMetrics Series(F err) {
  LocalizationMetrics m;
  for (int k = 0; k <= 80; ++k) {
    const double t = 0.5 * k;
    m.estimate_stamps_s.push_back(t);
    m.position_error_m.push_back(err(t));
  }
  return m;
}

std::vector<StatusSample> Statuses(EstimateStatus before, double lost_from, double tracking_from) {
  std::vector<StatusSample> s;
  for (int k = 0; k <= 80; ++k) {
    const double t = 0.5 * k;
    EstimateStatus st = before;
    if (t >= lost_from) st = EstimateStatus::kLost;
    if (t >= tracking_from) st = EstimateStatus::kTracking;
    s.push_back({t, k, st});
  }
  return s;
}

TEST(EventMetricsTest, AKidnapIsLostThenRecovers) {
  // Kidnap at 10 s: error 5 m from 10 to 20 s (0.9 m once at 15 s: not yet recovered), 0.2 m otherwise.
  const LocalizationMetrics est = Series([](double t) {
    if (t == 15.0) return 0.9;
    return t >= 10 && t < 20 ? 5.0 : 0.2;
  });
  const LocalizationMetrics odo = Series([](double t) { return t >= 10 ? 8.0 : 0.1; });
  const std::vector<EventMetrics> m =
      ComputeEventMetrics({{"teleport", 10.0, 0.0}}, est, odo, Statuses(EstimateStatus::kTracking, 12.0, 22.0), 40.0);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].kind, "teleport");
  EXPECT_DOUBLE_EQ(m[0].lost_after_s, 2.0);
  EXPECT_DOUBLE_EQ(m[0].recovered_after_s, 10.0);
  EXPECT_DOUBLE_EQ(m[0].tracking_after_s, 12.0);
  // Instant event: "during" is the 5 s after it (10 estimates, all 5 m), "after" the rest to the run's end.
  EXPECT_DOUBLE_EQ(m[0].during_end_s, 15.0);
  EXPECT_EQ(m[0].estimates_during, 10);
  EXPECT_DOUBLE_EQ(m[0].error_during_mean_m, 5.0);
  EXPECT_DOUBLE_EQ(m[0].odometry_error_during_mean_m, 8.0);
  EXPECT_EQ(m[0].estimates_after, 50);  // 15 .. 39.5 s
  EXPECT_NEAR(m[0].error_after_mean_m, (0.9 + 9 * 5.0 + 40 * 0.2) / 50.0, 1e-12);
}

TEST(EventMetricsTest, EachEventIsJudgedUpToTheNextOne) {
  // A fault window 5-10 s that never disturbs, then a kidnap at 20 s that never recovers.
  const LocalizationMetrics est = Series([](double t) { return t >= 20 ? 3.0 : 0.1; });
  const std::vector<EventMetrics> m =
      ComputeEventMetrics({{"laser_outage", 5.0, 5.0}, {"teleport", 20.0, 0.0}}, est, est,
                          Statuses(EstimateStatus::kTracking, 23.0, 1e9), 40.0);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_DOUBLE_EQ(m[0].end_s, 10.0);
  EXPECT_DOUBLE_EQ(m[0].next_s, 20.0);
  EXPECT_DOUBLE_EQ(m[0].lost_after_s, -1.0);  // the later `lost` belongs to the kidnap
  EXPECT_DOUBLE_EQ(m[0].recovered_after_s, 0.0);  // never left the radius
  EXPECT_DOUBLE_EQ(m[0].tracking_after_s, 0.0);
  EXPECT_NEAR(m[0].error_after_mean_m, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(m[1].lost_after_s, 3.0);
  EXPECT_DOUBLE_EQ(m[1].recovered_after_s, -1.0);
  EXPECT_DOUBLE_EQ(m[1].tracking_after_s, -1.0);
}

TEST(EventMetricsTest, NoEstimatesInAWindowIsNaN) {
  LocalizationMetrics empty;
  const std::vector<EventMetrics> m = ComputeEventMetrics({{"laser_outage", 5.0, 5.0}}, empty, empty, {}, 20.0);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(std::isnan(m[0].error_during_mean_m));
  EXPECT_TRUE(std::isnan(m[0].odometry_error_after_mean_m));
  EXPECT_EQ(m[0].estimates_during, 0);
  EXPECT_DOUBLE_EQ(m[0].recovered_after_s, -1.0);
  EXPECT_DOUBLE_EQ(m[0].lost_after_s, -1.0);
}

}  // namespace
}  // namespace simloc
