// A fixed-seed mutation test over the YAML loaders (issue 14's fuzzing, without libFuzzer): shipped world, robot
// and scenario files are damaged at the byte and token level (bytes flipped, dropped or repeated, lines cut,
// repeated or swapped, numbers replaced by extremes, brackets nested) and loaded. Each load must succeed or throw
// InputError: any other exception, a crash or a hang fails the test. Bounded: a fixed number of mutants each.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "localizer/common/input_error.h"
#include "sim/robot/robot_loader.h"
#include "sim/scenario/scenario.h"
#include "sim/world/world_loader.h"

namespace simloc::sim {
namespace {

// Spans of -?[0-9]+(\.[0-9]+)?(e-?[0-9]+)?, leftmost first. Scanned by hand: std::regex trips GCC 12's
// -Wmaybe-uninitialized inside <functional> under the sanitizer preset's -O2.
std::vector<std::pair<std::size_t, std::size_t>> NumberSpans(const std::string& s) {
  const auto digit = [&](std::size_t k) { return k < s.size() && s[k] >= '0' && s[k] <= '9'; };
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t j = i;
    if (s[j] == '-' && digit(j + 1)) ++j;
    if (!digit(j)) {
      ++i;
      continue;
    }
    while (digit(j)) ++j;
    if (j < s.size() && s[j] == '.' && digit(j + 1)) {
      ++j;
      while (digit(j)) ++j;
    }
    if (j < s.size() && s[j] == 'e') {
      std::size_t k = j + 1;
      if (k < s.size() && s[k] == '-') ++k;
      if (digit(k)) {
        j = k;
        while (digit(j)) ++j;
      }
    }
    spans.emplace_back(i, j - i);
    i = j;
  }
  return spans;
}

const std::filesystem::path kData(SIMLOC_DATA_DIR);

std::string Read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// One mutant of `text`, drawn with `rng` (portable: only raw 64-bit draws and modulo).
std::string Mutate(const std::string& text, std::mt19937_64& rng) {
  static const std::vector<std::string> kValues = {"1e300", "-1e300", "1e-320", "0", "-1", "nan", ".inf", "1e9",
                                                   "100000000", "[", "{", "]", "&a", "*a", "''", "!!binary x",
                                                   "[[[[[[[[[[", "18446744073709551616", "true", "~"};
  std::string s = text;
  auto pick = [&](std::size_t n) { return n == 0 ? std::size_t{0} : static_cast<std::size_t>(rng() % n); };
  const int edits = 1 + static_cast<int>(rng() % 3);
  for (int k = 0; k < edits; ++k) {
    switch (rng() % 8) {
      case 0:  // flip a byte
        if (!s.empty()) s[pick(s.size())] = static_cast<char>(rng() % 256);
        break;
      case 1: {  // drop a span
        const std::size_t at = pick(s.size()), len = 1 + pick(16);
        s.erase(at, len);
        break;
      }
      case 2: {  // repeat a span
        const std::size_t at = pick(s.size()), len = 1 + pick(32);
        s.insert(at, s.substr(at, len));
        break;
      }
      case 3: {  // a number becomes an extreme value or a YAML token
        const std::vector<std::pair<std::size_t, std::size_t>> spans = NumberSpans(s);
        if (spans.empty()) break;
        const auto [at, len] = spans[pick(spans.size())];
        s.replace(at, len, kValues[pick(kValues.size())]);
        break;
      }
      default: {  // line edits: cut, repeat, swap, indent
        std::vector<std::string> lines = Lines(s);
        if (lines.empty()) break;
        const std::size_t i = pick(lines.size()), j = pick(lines.size());
        switch (rng() % 4) {
          case 0: lines.erase(lines.begin() + static_cast<long>(i)); break;
          case 1: lines.insert(lines.begin() + static_cast<long>(i), lines[j]); break;
          case 2: std::swap(lines[i], lines[j]); break;
          default: lines[i] = "  " + lines[i]; break;
        }
        s = Join(lines);
        break;
      }
    }
  }
  return s;
}

struct Tally {
  int loaded = 0, input_errors = 0;
};

template <typename Load>
Tally Fuzz(const std::string& original, uint64_t seed, int count, Load load) {
  std::mt19937_64 rng(seed);
  Tally t;
  for (int i = 0; i < count; ++i) {
    const std::string mutant = Mutate(original, rng);
    try {
      load(mutant);
      ++t.loaded;
    } catch (const InputError& e) {
      ++t.input_errors;
      // Bounded messages: a mutant never turns into a huge error line.
      EXPECT_LT(std::string(e.what()).size(), 2000u) << "mutant " << i;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutant " << i << " threw " << typeid(e).name() << ": " << e.what() << "\n" << mutant;
    }
  }
  return t;
}

constexpr int kMutants = 400;

TEST(YamlMutationTest, WorldLoaderOnlyThrowsInputError) {
  for (const char* world : {"office.yaml", "campus.yaml", "bridge.yaml"}) {
    const std::filesystem::path file = kData / "worlds" / world;
    const Tally t = Fuzz(Read(file), 14, world == std::string("campus.yaml") ? kMutants / 8 : kMutants,
                         [&](const std::string& text) { LoadWorldFromString(text, file.string()); });
    EXPECT_GT(t.input_errors, 0) << world;  // the mutations do reach the checks
  }
}

TEST(YamlMutationTest, RobotLoaderOnlyThrowsInputError) {
  const std::filesystem::path file = kData / "robots" / "pioneer2at.yaml";
  const Tally t = Fuzz(Read(file), 15, kMutants, [&](const std::string& text) {
    const RobotDescription r = LoadRobotFromString(text, file.string());
    ValidateRobot(r);
  });
  EXPECT_GT(t.input_errors, kMutants / 10);
  EXPECT_GT(t.loaded, 0);
}

TEST(YamlMutationTest, ScenarioLoaderOnlyThrowsInputError) {
  // The scenario's world is the tiny test world, so each mutant loads fast.
  const std::filesystem::path file = kData / "tests" / "data" / "scenarios" / "short_drive.yaml";
  const Tally t = Fuzz(Read(file), 16, kMutants, [&](const std::string& text) { LoadScenarioFromString(text, file.string()); });
  EXPECT_GT(t.input_errors, kMutants / 10);
  EXPECT_GT(t.loaded, 0);
}

}  // namespace
}  // namespace simloc::sim
