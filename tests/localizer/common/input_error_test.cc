#include "localizer/common/input_error.h"

#include <gtest/gtest.h>

#include <string>

namespace simloc {
namespace {

TEST(InputErrorTest, FormatsFileLineKeyAndReason) {
  const InputError e("w.yaml", 7, "objects[2].size", "must be positive");
  EXPECT_STREQ(e.what(), "w.yaml:7: key 'objects[2].size': must be positive");
  EXPECT_EQ(e.line(), 7);
}

TEST(InputErrorTest, LongValuesAreCutSoTheLineStaysBounded) {
  const std::string huge_value(1'000'000, '9');
  const InputError e("s.yaml", 3, "duration_s", "expected a number, got '" + huge_value + "x'");
  const std::string line = e.what();
  EXPECT_LT(line.size(), 1000u);
  EXPECT_EQ(line.rfind("s.yaml:3: key 'duration_s': expected a number, got '999", 0), 0u) << line;
  EXPECT_NE(line.find("\u2026"), std::string::npos);
  EXPECT_NE(line.find("1000026 chars"), std::string::npos) << line;
  EXPECT_EQ(line.substr(line.size() - 3), "9x'");  // the end of the value survives too
  EXPECT_EQ(e.reason().size(), 1'000'026u);        // the full text stays available to code
}

TEST(InputErrorTest, LongKeysAreCutAndUtf8IsNotSplit) {
  std::string key;
  for (int i = 0; i < 500; ++i) key += "\u00e9";  // two bytes each
  const InputError e("s.yaml", 1, key, "unknown key");
  const std::string line = e.what();
  EXPECT_LT(line.size(), 400u);
  // Every byte of the first cut piece is whole: no lone continuation byte right before the ellipsis.
  const std::size_t cut = line.find("\u2026");
  ASSERT_NE(cut, std::string::npos);
  ASSERT_GE(cut, 2u);
  EXPECT_EQ(line.substr(cut - 2, 2), "\u00e9");
}

}  // namespace
}  // namespace simloc
