// Expectation checks: pass and fail with the measured value and the miss in the message.
#include "sim/evaluation/expectation_checks.h"

#include <gtest/gtest.h>

#include <limits>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/scenario/localizer_config.h"
#include "sim/scenario/scenario.h"

namespace simloc::sim {
namespace {

TEST(ExpectationChecksTest, ExpectationsPassAndFailWithTheMiss) {
  LocalizationMetrics m;
  m.position_error_mean_m = 0.42;
  m.yaw_error_mean_rad = DegToRad(1.0);
  m.converged_after_update = -1;
  m.global_success = false;
  std::vector<Expectation> e(4);
  e[0].metric = "position_error_mean_m";
  e[0].value = 0.3;
  e[1].metric = "yaw_error_mean_deg";
  e[1].value = 2.0;
  e[2].metric = "converged_within_updates";
  e[2].value = 20;
  e[3].metric = "global_success";
  e[3].op = Expectation::Op::kEquals;
  e[3].equals_value = true;
  const auto r = EvaluateExpectations(e, m);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_FALSE(r[0].ok);
  EXPECT_NE(r[0].message.find("measured 0.42"), std::string::npos) << r[0].message;
  EXPECT_NE(r[0].message.find("above the limit by 0.12"), std::string::npos) << r[0].message;
  EXPECT_TRUE(r[1].ok);
  EXPECT_FALSE(r[2].ok);  // never converged
  EXPECT_FALSE(r[3].ok);
  EXPECT_EQ(r[0].name, "position_error_mean_m <= 0.3000");
}

TEST(ExpectationChecksTest, UnknownMetricIsBadInput) {
  EXPECT_THROW(ExpectationMetricValue("no_such_metric", LocalizationMetrics{}), InputError);
}

TEST(ExpectationChecksTest, EveryKnownMetricHasAValueAndStatusNeverIsInfinitelyLate) {
  LocalizationMetrics m;
  m.status = ComputeStatusMetrics({{0.0, 0, EstimateStatus::kTracking},
                                   {0.5, 1, EstimateStatus::kTracking},
                                   {1.0, 2, EstimateStatus::kLost}},
                                  {0.8});
  for (const auto& [name, is_bool] : KnownExpectationMetrics()) {
    if (name == "route_completed") continue;  // a fact of the run, not a metric: RouteCompletedCheck judges it
    EXPECT_NO_THROW(ExpectationMetricValue(name, m)) << name;
  }
  EXPECT_EQ(ExpectationMetricValue("lost_after_event_updates", m), 1.0);
  EXPECT_DOUBLE_EQ(ExpectationMetricValue("lost_after_event_s", m), 0.2);
  EXPECT_EQ(ExpectationMetricValue("lost_within_updates", m), 2.0);
  EXPECT_EQ(ExpectationMetricValue("final_status_lost", m), 1.0);
  EXPECT_EQ(ExpectationMetricValue("final_status_tracking", m), 0.0);
  EXPECT_EQ(ExpectationMetricValue("tracking_longest_updates", m), 2.0);
  EXPECT_DOUBLE_EQ(ExpectationMetricValue("status_share_tracking", m), 2.0 / 3.0);
  EXPECT_EQ(ExpectationMetricValue("tracking_from_update", m), std::numeric_limits<double>::infinity());
  // No status at all (a run without updates) is not a final status of any kind.
  const LocalizationMetrics none;
  EXPECT_EQ(ExpectationMetricValue("final_status_uncertain", none), 0.0);
  EXPECT_EQ(ExpectationMetricValue("first_tracking_s", none), std::numeric_limits<double>::infinity());
}

TEST(ExpectationChecksTest, ARouteThatEndsMustBeDrivenToItsEnd) {
  Scenario s;  // no expect section: the default for a route that ends applies
  s.controller.kind = ControllerSpec::Kind::kWaypoints;
  s.controller.route.loop = false;
  const auto unfinished = RouteCompletedCheck(s, false, 12.5);
  ASSERT_TRUE(unfinished.has_value());
  EXPECT_FALSE(unfinished->ok);
  EXPECT_NE(unfinished->message.find("duration_s ended first"), std::string::npos) << unfinished->message;
  const auto finished = RouteCompletedCheck(s, true, 40.0);
  ASSERT_TRUE(finished.has_value());
  EXPECT_TRUE(finished->ok);
}

TEST(ExpectationChecksTest, ALoopOrAScriptNeedsNoRouteCheckByDefault) {
  Scenario s;
  s.controller.kind = ControllerSpec::Kind::kWaypoints;
  s.controller.route.loop = true;
  EXPECT_FALSE(RouteCompletedCheck(s, false, 3.0).has_value());
  s.controller.kind = ControllerSpec::Kind::kVelocityScript;
  EXPECT_FALSE(RouteCompletedCheck(s, false, 3.0).has_value());
}

}  // namespace
}  // namespace simloc::sim
