#include "sim/common/yaml_reader.h"

#include <gtest/gtest.h>

namespace simloc::sim {
namespace {

TEST(YamlReaderTest, ReadsTypedValues) {
  const YamlReader r = YamlReader::LoadString("a: 1.5\nb: 3\nc: hello\nd: [1, 2, 3]\n", "t.yaml");
  EXPECT_DOUBLE_EQ(r.Get<double>("a"), 1.5);
  EXPECT_EQ(r.Get<int>("b"), 3);
  EXPECT_EQ(r.Get<std::string>("c"), "hello");
  EXPECT_EQ(r.GetVector("d", 3)[2], 3.0);
  EXPECT_NO_THROW(r.Finish());
}

TEST(YamlReaderTest, UnknownKeyNamesFileLineAndKey) {
  const YamlReader r = YamlReader::LoadString("a: 1\nbogus: 2\n", "t.yaml");
  r.Get<double>("a");
  try {
    r.Finish();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "t.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "bogus");
  }
}

TEST(YamlReaderTest, WrongTypeNamesNestedKey) {
  const YamlReader r = YamlReader::LoadString("robot:\n  mass: heavy\n", "t.yaml");
  try {
    r.Child("robot").Get<double>("mass");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "robot.mass");
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(YamlReaderTest, MalformedYamlReportsLine) {
  try {
    YamlReader::LoadString("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_GT(e.line(), 0);
  }
}

TEST(YamlReaderTest, NegativeSizeIsRejected) {
  const YamlReader r = YamlReader::LoadString("radius: -1\n", "t.yaml");
  EXPECT_THROW(r.GetPositive("radius"), InputError);
}

TEST(YamlReaderTest, MissingFileIsInputError) {
  EXPECT_THROW(YamlReader::LoadFile("/nonexistent/file.yaml"), InputError);
}

}  // namespace
}  // namespace simloc::sim
