// SweepSpec: the grid and configurations expand in file order, seeds as ranges and lists, comparisons pick
// configurations by name or settings, bounds; every bad input is an InputError naming file, line and key.
#include "sim/sweep/sweep_file.h"

#include <gtest/gtest.h>

#include "sim/sweep/sweep_plan.h"

namespace simloc::sim {
namespace {

const std::string kData = SIMLOC_DATA_DIR;

SweepSpec Load(const std::string& text) { return LoadSweepFromString(text, "test_sweep.yaml", kData + "/scenarios"); }

// Expects an InputError whose key contains `key` and whose line is `line` (0: not checked).
void ExpectError(const std::string& text, const std::string& key, int line = 0) {
  try {
    Load(text);
    FAIL() << "no error for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test_sweep.yaml");
    EXPECT_NE(e.key().find(key), std::string::npos) << "key '" << e.key() << "', want '" << key << "': " << e.what();
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  }
}

const std::string kBase = "scenarios: [office_tracking_fast]\nseeds: 1-3\n";

TEST(SweepFileTest, GridTimesConfigurationsInFileOrder) {
  const SweepSpec s = Load(
      "name: t\nscenarios: [office_tracking_fast]\n"
      "configurations:\n  - {name: short, set: {duration_s: 5}}\n  - {name: long, set: {duration_s: 10}}\n"
      "grid:\n  localizer.particles: [100, 200]\n  localizer.init.tracking.sigma_xy_m: [0.1, 0.3]\n"
      "seeds: [4, 1-2]\ntimeout_s: 60\n"
      "metrics: {err: position_error_m.mean, ok: global_success}\n"
      "curves: {r: \"per_update[].convergence_rate\"}\n"
      "histograms: {final: position_error_m.final}\n"
      "comparisons:\n  - {a: {localizer.particles: 100, duration_s: 5, localizer.init.tracking.sigma_xy_m: 0.1},"
      " b: c001, metric: err}\n"
      "expect:\n  - {min_successes: 2}\n  - {configuration: c003, metric: err, mean_at_most: 0.5}\n");
  EXPECT_EQ(s.name, "t");
  ASSERT_EQ(s.configurations.size(), 8u);
  EXPECT_EQ(s.configurations[0].id, "c000");
  EXPECT_EQ(s.configurations[0].name, "short localizer.particles=100 localizer.init.tracking.sigma_xy_m=0.1");
  EXPECT_EQ(SettingValue(s.configurations[1], "localizer.init.tracking.sigma_xy_m"), "0.3");
  EXPECT_EQ(SettingValue(s.configurations[2], "localizer.particles"), "200");
  EXPECT_EQ(SettingValue(s.configurations[4], "duration_s"), "10");
  EXPECT_EQ(s.seeds, (std::vector<uint64_t>{4, 1, 2}));
  EXPECT_EQ(s.timeout_s, 60);
  ASSERT_EQ(s.comparisons.size(), 1u);
  EXPECT_EQ(s.comparisons[0].a, 0u);
  EXPECT_EQ(s.comparisons[0].b, 1u);
  ASSERT_EQ(s.bounds.size(), 2u);
  EXPECT_EQ(*s.bounds[0].min_successes, 2);
  EXPECT_EQ(*s.bounds[1].configuration, 3u);
  EXPECT_EQ(s.grid_keys.size(), 2u);
  EXPECT_EQ(s.curves[0].path, "per_update[].convergence_rate");
}

TEST(SweepFileTest, SeedLists) {
  EXPECT_EQ(ParseSeedList("1-3,7", "f", 1, "seeds"), (std::vector<uint64_t>{1, 2, 3, 7}));
  EXPECT_THROW(ParseSeedList("3-1", "f", 1, "seeds"), InputError);
  EXPECT_THROW(ParseSeedList("1,1", "f", 1, "seeds"), InputError);
  EXPECT_THROW(ParseSeedList("x", "f", 1, "seeds"), InputError);
  EXPECT_THROW(ParseSeedList("-1", "f", 1, "seeds"), InputError);
}

TEST(SweepFileTest, PlanAndShardsCoverEveryRunOnce) {
  const SweepSpec s = Load(kBase + "grid: {localizer.particles: [100, 200, 300]}\n");
  const auto all = PlanRuns(s);
  ASSERT_EQ(all.size(), 9u);
  EXPECT_EQ(all[0].key, "c000_s1");
  EXPECT_EQ(all[8].key, "c002_s3");
  std::vector<int> seen(all.size(), 0);
  for (int i = 0; i < 4; ++i) {
    for (const PlannedRun& r : PlanRuns(s, ParseShard(std::to_string(i) + "/4"))) {
      EXPECT_EQ(static_cast<int>(r.index % 4), i);
      ++seen[r.index];
    }
  }
  for (int n : seen) EXPECT_EQ(n, 1);
  EXPECT_THROW(ParseShard("4/4"), InputError);
  EXPECT_THROW(ParseShard("1"), InputError);
  EXPECT_THROW(ParseShard("a/2"), InputError);
  EXPECT_THROW(ParseShard("0/0"), InputError);
}

TEST(SweepFileTest, BadInputNamesFileLineAndKey) {
  ExpectError(kBase + "colour: red\n", "colour", 3);
  ExpectError("seeds: 1-3\n", "scenarios");
  ExpectError("scenarios: [no_such_scenario]\nseeds: 1\n", "scenarios", 1);
  ExpectError("scenarios: [office_tracking_fast]\n", "seeds");
  ExpectError("scenarios: [office_tracking_fast]\nseeds: 5-2\n", "seeds", 2);
  ExpectError(kBase + "grid: {localizer.particles: 100}\n", "localizer.particles", 3);
  ExpectError(kBase + "grid: {localizer.particles: []}\n", "localizer.particles");
  ExpectError(kBase + "grid: {localizer.particles: [1, 1]}\n", "localizer.particles");
  ExpectError(kBase + "grid: {\"a..b\": [1]}\n", "a..b");
  ExpectError(kBase + "metrics: {e: \"per_update[].x\"}\n", "e", 3);
  ExpectError(kBase + "curves: {e: position_error_m.mean}\n", "e", 3);
  ExpectError(kBase + "metrics: {e: x}\ncurves: {e: \"a[].b\"}\n", "e");
  ExpectError(kBase + "configurations:\n  - {name: a}\n  - {name: a}\n", "name", 5);
  ExpectError(kBase + "configurations:\n  - {name: a, sett: {}}\n", "sett", 4);
  ExpectError(kBase + "metrics: {e: x}\ncomparisons:\n  - {a: c000, b: c000, metric: e}\n", "b", 5);
  ExpectError(kBase + "metrics: {e: x}\ncomparisons:\n  - {a: c000, b: c009, metric: e}\n", "b", 5);
  ExpectError(kBase + "grid: {localizer.particles: [1, 2]}\nmetrics: {e: x}\ncomparisons:\n  - {a: c000, b: c001, metric: f}\n",
              "metric", 6);
  ExpectError(kBase + "grid: {localizer.particles: [1, 2]}\nmetrics: {e: x}\ncomparisons:\n"
              "  - {a: c000, b: c001, metric: e, tests: [ttest]}\n", "tests");
  ExpectError(kBase + "expect:\n  - {min_successes: 4}\n", "min_successes", 4);
  ExpectError(kBase + "expect:\n  - {min_successes: 1, min_success_rate: 0.5}\n", "expect");
  ExpectError(kBase + "timeout_s: 0\n", "timeout_s", 3);
}

}  // namespace
}  // namespace simloc::sim
