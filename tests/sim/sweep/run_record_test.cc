// RunRecord: values by dotted path from a metrics.json (numbers, booleans, missing values, lists with []),
// outcomes from exit statuses, and the record's JSON round trip.
#include "sim/sweep/run_record.h"

#include <gtest/gtest.h>

#include <csignal>

namespace simloc::sim {
namespace {

SweepSpec Spec() {
  SweepSpec s;
  s.metrics = {{"err", "position_error_m.mean", 1}, {"ok", "global_success", 2}, {"none", "no.such", 3},
               {"second", "per_update[1].ess", 4}};
  s.curves = {{"r", "per_update[].convergence_rate", 5}};
  s.histograms = {{"final", "position_error_m.final", 6}};
  return s;
}

const char* kMetrics = R"({"position_error_m": {"mean": 0.25, "final": 0.5}, "global_success": true,
  "per_update": [{"convergence_rate": 0.1, "ess": 7}, {"convergence_rate": 0.9, "ess": 8}, {"ess": 9}]})";

TEST(RunRecordTest, ExtractsByPath) {
  RunRecord r;
  ExtractRunValues(kMetrics, Spec(), r);
  EXPECT_EQ(*r.metrics.at("err"), 0.25);
  EXPECT_EQ(*r.metrics.at("ok"), 1.0);
  EXPECT_FALSE(r.metrics.at("none").has_value());
  EXPECT_EQ(*r.metrics.at("second"), 8.0);
  EXPECT_EQ(r.series.at("r"), (std::vector<double>{0.1, 0.9}));  // the third update has no rate
  EXPECT_EQ(r.series.at("final"), (std::vector<double>{0.5}));
}

TEST(RunRecordTest, NoMetricsFileLeavesEverythingMissing) {
  RunRecord r;
  ExtractRunValues("", Spec(), r);
  EXPECT_FALSE(r.metrics.at("err").has_value());
  EXPECT_TRUE(r.series.at("r").empty());
  EXPECT_THROW(ExtractRunValues("{not json", Spec(), r), std::runtime_error);
}

TEST(RunRecordTest, OutcomesFromStatus) {
  EXPECT_EQ(OutcomeFromStatus(0, 0, false), RunOutcome::kSuccess);
  EXPECT_EQ(OutcomeFromStatus(1, 0, false), RunOutcome::kFailed);
  EXPECT_EQ(OutcomeFromStatus(2, 0, false), RunOutcome::kBadInput);
  EXPECT_EQ(OutcomeFromStatus(3, 0, false), RunOutcome::kCrash);
  EXPECT_EQ(OutcomeFromStatus(-1, SIGSEGV, false), RunOutcome::kCrash);
  EXPECT_EQ(OutcomeFromStatus(-1, SIGKILL, true), RunOutcome::kTimeout);
}

TEST(RunRecordTest, JsonRoundTrip) {
  RunRecord r;
  r.key = "c001_s7";
  r.configuration = "c001";
  r.seed = 7;
  r.outcome = RunOutcome::kTimeout;
  r.exit_code = -1;
  r.term_signal = 9;
  r.wall_s = 1.5;
  ExtractRunValues(kMetrics, Spec(), r);
  const RunRecord back = ParseRunRecord(RunRecordJson(r), "x.json");
  EXPECT_EQ(back.key, r.key);
  EXPECT_EQ(back.seed, 7u);
  EXPECT_EQ(back.outcome, RunOutcome::kTimeout);
  EXPECT_EQ(back.term_signal, 9);
  EXPECT_EQ(back.metrics, r.metrics);
  EXPECT_EQ(back.series, r.series);
  EXPECT_THROW(ParseRunRecord("{}", "x.json"), std::runtime_error);
}

}  // namespace
}  // namespace simloc::sim
