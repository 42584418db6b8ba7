// Expectation checks: pass and fail with the measured value and the miss in the message.
#include "sim/evaluation/expectation_checks.h"

#include <gtest/gtest.h>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"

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

}  // namespace
}  // namespace simloc::sim
