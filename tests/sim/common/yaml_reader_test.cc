#include "sim/common/yaml_reader.h"

#include <gtest/gtest.h>

namespace simloc::sim {
namespace {

std::string ExpectKey(const YamlReader& r, const std::string& key) {
  try {
    r.Get<double>(key);
  } catch (const InputError& e) {
    return e.key();
  }
  return "<no error>";
}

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

// Finite but absurd numbers never reach a parser: magnitudes past 1e9 and subnormals (issue 14).
TEST(YamlReaderTest, AbsurdMagnitudesAndSubnormalsAreRejected) {
  const YamlReader r = YamlReader::LoadString("big: 1e300\ntiny: 1e-320\nok: 1e9\nsmall: 1e-300\nzero: 0\nv: [1, 2e10]\n", "t.yaml");
  try {
    r.Get<double>("big");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "big");
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.reason().find("absurd magnitude"), std::string::npos) << e.reason();
  }
  EXPECT_EQ(ExpectKey(r, "tiny"), "tiny");
  EXPECT_DOUBLE_EQ(r.Get<double>("ok"), 1e9);
  EXPECT_DOUBLE_EQ(r.Get<double>("small"), 1e-300);  // normal: a consumer's own range decides
  EXPECT_DOUBLE_EQ(r.Get<double>("zero"), 0.0);
  EXPECT_THROW(r.GetVector("v", 2), InputError);
}

TEST(YamlReaderTest, RangesAreReportedReadably) {
  const YamlReader r = YamlReader::LoadString("a: 0.0000001\nn: 7\n", "t.yaml");
  try {
    r.GetInRange("a", 1e-3, 1e4);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("[0.001, 10000], got 1e-07"), std::string::npos) << e.reason();
  }
  EXPECT_THROW(r.GetInRange("missing", 0, 1), InputError);
  EXPECT_EQ(r.GetIntInRange("n", 1, 10, 3), 7);
  EXPECT_THROW(r.GetIntInRange("n", 1, 5, 3), InputError);
}

TEST(YamlReaderTest, MissingFileIsInputError) {
  EXPECT_THROW(YamlReader::LoadFile("/nonexistent/file.yaml"), InputError);
}

TEST(YamlReaderTest, DuplicateKeyNamesTheSecondLineAndTheFirst) {
  try {
    YamlReader::LoadString("name: x\nduration_s: 2\nother: 1\nduration_s: 7\n", "s.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "s.yaml");
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "duration_s");
    EXPECT_NE(e.reason().find("line 2"), std::string::npos) << e.what();
  }
}

TEST(YamlReaderTest, DuplicateKeysAreFoundInNestedMapsAndSequences) {
  try {
    YamlReader::LoadString("a:\n  b: {x: 1, x: 3}\n", "s.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "a.b.x");
  }
  try {
    YamlReader::LoadString("objects:\n  - {size: 1}\n  - size: 1\n    kind: box\n    size: 2\n", "w.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.key(), "objects[1].size");
  }
  // The same key in two different mappings is fine.
  EXPECT_NO_THROW(YamlReader::LoadString("a: {x: 1}\nb: {x: 1}\nc: [{x: 1}, {x: 2}]\n", "s.yaml"));
}

TEST(YamlReaderTest, AKeyThatIsAListOrAMappingIsAnInputError) {
  // A dropped `room:` leaves a flow sequence as a key (with a null value): an InputError on its line, not
  // yaml-cpp's bad conversion when the keys are later read.
  for (const char* text : {"objects:\n  - {kind: box, size: [1, 2], [0, 0, 9]}\n", "a: 1\n{x: 1}: 2\n",
                           "a: 1\n? [1, 2]\n: 3\n"}) {
    SCOPED_TRACE(text);
    try {
      YamlReader::LoadString(text, "w.yaml");
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "w.yaml");
      EXPECT_EQ(e.line(), 2);
      EXPECT_NE(e.reason().find("plain name"), std::string::npos) << e.what();
    }
  }
}

TEST(YamlReaderTest, DeepNestingNamesTheLimit) {
  const std::string deep = "duration_s: " + std::string(100'000, '[') + std::string(100'000, ']') + "\n";
  try {
    YamlReader::LoadString(deep, "deep.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "deep.yaml");
    EXPECT_NE(e.reason().find("nested deeper than"), std::string::npos) << e.what();
    EXPECT_EQ(e.reason().find("bad file"), std::string::npos) << e.what();
  }
}

TEST(YamlReaderTest, AliasExpansionIsBounded) {
  // Ten levels of ten aliases each: 10^10 nodes if walked naively.
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 10; ++i) {
    const std::string prev = "*l" + std::to_string(i - 1);
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) text += prev + (j < 9 ? ", " : "");
    text += "]\n";
  }
  try {
    YamlReader::LoadString(text, "laughs.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("expands to more than"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simloc::sim
