// YamlOverride: parsing KEY.PATH=VALUE, applying it to a loaded tree (replacing, adding, through lists), and the
// errors for bad paths; through LoadScenario, an unknown key set by an override is an error naming it.
#include "sim/common/yaml_overrides.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sim/scenario/scenario.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

TEST(YamlOverridesTest, ParsesKeyPathAndValue) {
  const YamlOverride o = ParseYamlOverride("localizer.particles=1000");
  EXPECT_EQ(o.key_path, "localizer.particles");
  EXPECT_EQ(o.value_yaml, "1000");
  EXPECT_EQ(ParseYamlOverride("a.b=[1, 2]").value_yaml, "[1, 2]");
  EXPECT_EQ(ParseYamlOverride("a=x=y").value_yaml, "x=y");  // the first '=' splits
  const std::vector<std::string> parts = SplitYamlKeyPath("objects[3].size");
  EXPECT_EQ(parts, (std::vector<std::string>{"objects", "[3]", "size"}));
}

TEST(YamlOverridesTest, RejectsBadOverrides) {
  EXPECT_THROW(ParseYamlOverride("no_equals"), InputError);
  EXPECT_THROW(ParseYamlOverride("=5"), InputError);
  EXPECT_THROW(ParseYamlOverride("a..b=5"), InputError);
  EXPECT_THROW(ParseYamlOverride("a.=5"), InputError);
  EXPECT_THROW(ParseYamlOverride("a[x]=5"), InputError);
  EXPECT_THROW(ParseYamlOverride("a=[1, 2"), InputError);  // value not YAML
  try {
    ParseYamlOverride("a b=1");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.key(), "a b");
  }
}

TEST(YamlOverridesTest, ReplacesAddsAndIndexes) {
  YAML::Node root = YAML::Load("a: {b: 1, c: [10, 20]}\nd: x\n");
  ApplyYamlOverrides(root,
                     {{"a.b", "2"}, {"a.c[1]", "30"}, {"a.new", "true"}, {"e.f.g", "hello"}, {"d", "\"a: b\""}},
                     "f.yaml");
  EXPECT_EQ(root["a"]["b"].as<int>(), 2);
  EXPECT_EQ(root["a"]["c"][0].as<int>(), 10);
  EXPECT_EQ(root["a"]["c"][1].as<int>(), 30);
  EXPECT_TRUE(root["a"]["new"].as<bool>());
  EXPECT_EQ(root["e"]["f"]["g"].as<std::string>(), "hello");
  EXPECT_EQ(root["d"].as<std::string>(), "a: b");
}

TEST(YamlOverridesTest, PathThroughAValueOrPastAListIsAnError) {
  YAML::Node root = YAML::Load("a: 1\nl: [1, 2]\n");
  EXPECT_THROW(ApplyYamlOverrides(root, {{"a.b", "2"}}, "f.yaml"), InputError);
  EXPECT_THROW(ApplyYamlOverrides(root, {{"l[2]", "2"}}, "f.yaml"), InputError);
  EXPECT_THROW(ApplyYamlOverrides(root, {{"a[0]", "2"}}, "f.yaml"), InputError);
  EXPECT_THROW(ApplyYamlOverrides(root, {{"l.x", "2"}}, "f.yaml"), InputError);
}

TEST(YamlOverridesTest, ScalarTextQuotesWhatYamlWouldReadOtherwise) {
  EXPECT_EQ(YamlScalarText("1000"), "1000");
  EXPECT_EQ(YamlScalarText("global"), "global");
  EXPECT_EQ(YamlScalarText("a: b"), "\"a: b\"");
  EXPECT_EQ(YamlScalarText("[1"), "\"[1\"");
  EXPECT_EQ(YamlScalarText(""), "\"\"");
}

TEST(YamlOverridesTest, ScenarioOverridesAreCheckedStrictly) {
  const std::string scenario = std::string(SIMLOC_DATA_DIR) + "/scenarios/office_tracking_fast.yaml";
  const Scenario plain = LoadScenario(scenario);
  const Scenario changed = LoadScenario(scenario, {{"duration_s", "7"}, {"seed", "42"}});
  EXPECT_EQ(changed.duration_s, 7.0);
  EXPECT_EQ(changed.seed, 42u);
  EXPECT_NE(plain.duration_s, 7.0);
  try {
    LoadScenario(scenario, {{"duration_z", "7"}});
    FAIL() << "an unknown top-level key must be an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "duration_z");
  }
  try {
    LoadScenario(scenario, {{"duration_s", "fast"}});
    FAIL() << "a wrong type must be an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "duration_s");
  }
}

}  // namespace
}  // namespace simloc::sim
