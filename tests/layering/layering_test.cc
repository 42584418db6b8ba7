// Self-test of the layering check: a tiny tree (tests/data/layering/tree) with one include of each kind of
// break, so the check is shown to fail when a forbidden include is added, and tables that break the rules.
#include "tests/layering/layering.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/test_support/temp_dir.h"

namespace simloc::layering {
namespace {

namespace fs = std::filesystem;
const fs::path kTree = fs::path(SIMLOC_DATA_DIR) / "tests" / "data" / "layering" / "tree";

std::vector<std::string> Report(const std::vector<Violation>& violations) {
  std::vector<std::string> lines;
  for (const Violation& v : violations) lines.push_back(Format(v));
  return lines;
}

TEST(LayeringTest, ReportsEveryForbiddenIncludeWithFileLineAndRule) {
  std::vector<std::string> errors;
  const Rules rules = ParseRules(kTree / "docs" / "architecture.md", errors);
  ASSERT_TRUE(errors.empty()) << errors.front();
  ASSERT_EQ(rules.rows.size(), 3u);
  const std::vector<std::string> report = Report(CheckTree(kTree, {"localizer", "sim"}, rules));
  const std::vector<std::string> expected = {
      "localizer/high/high.cc:3: #include <yaml-cpp/yaml.h>: localizer/high may not include yaml-cpp (its "
      "libraries: Eigen)",
      "localizer/high/high.cc:5: #include \"sim/world/world_description.h\": localizer/high may not include "
      "sim/world (it may include: localizer/low)",
      "sim/stray/stray.cc:1: #include <vector>: no row of the allowed-dependency table covers sim/stray",
      "sim/top/top.cc:4: #include \"localizer/high/internal/detail.h\": localizer/high/internal/ is "
      "implementation of localizer/high: only localizer/high and tests/localizer/high include it",
      "sim/top/top.cc:5: #include \"localizer/high/other.h\": sim/top may not include localizer/high (it may "
      "include: localizer/low, localizer/high/high.h)",
      "sim/top/top.cc:7: #include <boost/any.hpp>: unknown third-party header: add its library to the libraries "
      "table of docs/architecture.md",
      "sim/top/top.cc:8: #include \"top_local.h\": project headers are included by their path from the "
      "repository root",
  };
  EXPECT_EQ(report, expected);
}

TEST(LayeringTest, ReportsTableRowsTheCMakeLinksDoNotBack) {
  std::vector<std::string> errors;
  const Rules rules = ParseRules(kTree / "docs" / "architecture.md", errors);
  ASSERT_TRUE(errors.empty()) << errors.front();
  const std::vector<std::string> expected = {
      "sim/orphan (x_orphan) has no row in the allowed-dependency table",
      "docs row sim/top allows yaml-cpp but x_top does not link it",
  };
  EXPECT_EQ(CheckLinks(kTree, {"localizer", "sim"}, rules), expected);
}

// A table in a temporary folder of its own.
class LayeringTableTest : public ::testing::Test {
 protected:
  std::vector<std::string> Errors(const std::string& rules_rows) {
    std::ofstream(dir_ / "a.md") << "<!-- layering:libraries -->\n| Library | Include prefixes | CMake targets |\n"
                                    "|---|---|---|\n| Eigen | `Eigen/` | `Eigen3::Eigen` |\n"
                                    "<!-- /layering:libraries -->\n<!-- layering:rules -->\n"
                                    "| Folder | Project | Libraries |\n|---|---|---|\n"
                                 << rules_rows << "<!-- /layering:rules -->\n";
    std::vector<std::string> errors;
    ParseRules(dir_ / "a.md", errors);
    return errors;
  }
  simloc::test_support::ScopedTempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

TEST_F(LayeringTableTest, AFolderMayUseOnlyFoldersListedAboveIt) {
  EXPECT_TRUE(Errors("| `a` | — | Eigen |\n| `b` | `a` | — |\n").empty());
  const std::vector<std::string> errors = Errors("| `b` | `a` | — |\n| `a` | — | Eigen |\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("a.md:9: b may not use a: its folder has no row above b"), std::string::npos) << errors[0];
}

TEST_F(LayeringTableTest, UnknownLibrariesAndMalformedRowsAreErrors) {
  EXPECT_EQ(Errors("| `a` | — | Boost |\n").size(), 1u);
  EXPECT_EQ(Errors("| `a` | — |\n").size(), 1u);
  EXPECT_EQ(Errors("| `a` | `x/**` | — |\n").size(), 1u) << "only test rows may allow whole trees";
  EXPECT_TRUE(Errors("| `tests/**` | `x/**` | Eigen |\n").empty());
}

TEST_F(LayeringTableTest, AMissingTableIsAnError) {
  std::ofstream(dir_ / "b.md") << "no tables\n";
  std::vector<std::string> errors;
  ParseRules(dir_ / "b.md", errors);
  EXPECT_EQ(errors.size(), 2u);
}

}  // namespace
}  // namespace simloc::layering
