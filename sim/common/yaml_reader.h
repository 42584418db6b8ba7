// YamlReader: strict, typed access to one YAML mapping or sequence, with errors that name the file, the line
// and the key. Every key a parser reads is recorded; Finish() rejects the keys nobody read, so unknown keys
// are errors everywhere (../shared/DESIGN.md section 4). Parse files once here, at the edge, into typed structs.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "localizer/common/input_error.h"

namespace simloc::sim {

class YamlReader {
 public:
  // Loads a file; missing files and YAML syntax errors throw InputError with the line.
  static YamlReader LoadFile(const std::filesystem::path& path);
  // Parses text (tests build tiny inputs inline); `name` stands in for the file name in errors.
  static YamlReader LoadString(const std::string& text, const std::string& name = "<string>");

  YamlReader(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);

  const std::string& file() const { return *file_; }
  std::filesystem::path Directory() const;  // folder of the file, for relative paths inside it
  int line() const;                         // 1-based line of this node
  const std::string& path() const { return path_; }  // dotted key path, e.g. "objects[3].size"

  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }
  bool Has(std::string_view key) const;

  // Required and optional scalars. Wrong types throw with the key's line.
  template <typename T>
  T Get(std::string_view key) const;
  template <typename T>
  T Get(std::string_view key, const T& fallback) const;
  template <typename T>
  std::optional<T> Optional(std::string_view key) const;

  // Numbers with a range check: Positive (> 0), NonNegative (>= 0), InRange [lo, hi]. Every number read from a
  // file is also finite, not subnormal and at most kMaxAbsNumber in magnitude (no quantity here is larger), so
  // 1e300 or 1e-320 never reaches a consumer whatever its own range; docs/formats.md, "Value ranges".
  static constexpr double kMaxAbsNumber = 1e9;
  double GetPositive(std::string_view key) const;
  double GetPositive(std::string_view key, double fallback) const;
  double GetNonNegative(std::string_view key, double fallback) const;
  double GetInRange(std::string_view key, double lo, double hi, double fallback) const;
  double GetInRange(std::string_view key, double lo, double hi) const;  // required
  // An integer in [lo, hi] (counts, pixels, beams).
  int GetIntInRange(std::string_view key, int lo, int hi, int fallback) const;
  // A fixed-length list of numbers, e.g. `size: [1, 2, 3]`.
  Eigen::VectorXd GetVector(std::string_view key, int length) const;
  std::optional<Eigen::VectorXd> OptionalVector(std::string_view key, int length) const;
  // One of the given words.
  std::string GetEnum(std::string_view key, const std::vector<std::string>& allowed, const std::string& fallback) const;

  YamlReader Child(std::string_view key) const;  // required
  std::optional<YamlReader> OptionalChild(std::string_view key) const;
  std::vector<YamlReader> Items() const;  // elements of this sequence (throws if not a sequence)
  std::vector<std::string> Keys() const;  // keys of this mapping, in file order

  // The scalar value of this node itself.
  template <typename T>
  T As() const;

  // Throws for the first key of this mapping that was never read.
  void Finish() const;

  [[noreturn]] void Fail(std::string_view key, const std::string& reason) const;
  [[noreturn]] void FailHere(const std::string& reason) const;

 private:
  YAML::Node Lookup(std::string_view key) const;
  void Mark(std::string_view key) const;
  std::string KeyPath(std::string_view key) const;
  int LineOf(std::string_view key) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> read_keys_;
};

}  // namespace simloc::sim
