#include "sim/common/yaml_reader.h"

#include <yaml-cpp/depthguard.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

namespace simloc::sim {
namespace {

template <typename T>
const char* TypeName() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean (true/false)";
  if constexpr (std::is_same_v<T, std::string>) return "a string";
  if constexpr (std::is_integral_v<T>) return "an integer";
  if constexpr (std::is_floating_point_v<T>) return "a number";
  return "a value";
}

// yaml-cpp keeps both entries of a repeated key and a lookup returns the first, so `duration_s: 2` followed
// by `duration_s: 7` would silently run for 2 s. Every mapping of the document is checked once, iteratively
// (no recursion on hostile nesting), within a node budget: aliases share nodes, so a "billion laughs" document
// would expand exponentially in a walk and in the readers after it.
void CheckNoDuplicateKeys(const YAML::Node& root, const std::string& file) {
  constexpr long kMaxNodes = 2'000'000;
  std::vector<std::pair<YAML::Node, std::string>> stack{{root, ""}};
  long visited = 0;
  while (!stack.empty()) {
    auto [node, path] = std::move(stack.back());
    stack.pop_back();
    if (++visited > kMaxNodes) {
      throw InputError(file, 0, "",
                       "the document expands to more than " + std::to_string(kMaxNodes) +
                           " nodes (aliases of aliases?); refusing to read it");
    }
    if (node.IsMap()) {
      std::map<std::string, int> first_line;
      for (auto it = node.begin(); it != node.end(); ++it) {
        const YAML::Node key = it->first;  // a copy: the iterator hands out a proxy that dies with the expression
        const int line = key.Mark().is_null() ? 0 : key.Mark().line + 1;
        // A key that is a list or a mapping (`{size: [1, 2], [0, 0, 9]}`: a dropped `room:`) would make every
        // later key lookup throw yaml-cpp's bad conversion instead of an InputError.
        if (!key.IsScalar()) {
          throw InputError(file, line, path, "a key must be a plain name, not a list, a mapping or empty (a missing 'key:'?)");
        }
        const std::string key_text = key.Scalar();
        const std::string key_path = path.empty() ? key_text : path + "." + key_text;
        const auto [where, inserted] = first_line.emplace(key_text, line);
        if (!inserted) {
          throw InputError(file, line, key_path,
                           "duplicate key (first given on line " + std::to_string(where->second) +
                               "); each key may appear once");
        }
        stack.emplace_back(it->second, key_path);
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) stack.emplace_back(node[i], path + "[" + std::to_string(i) + "]");
    }
  }
}

}  // namespace

YamlReader YamlReader::LoadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), 0, "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return LoadString(ss.str(), path.string());
}

YamlReader YamlReader::LoadString(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message here is a meaningless "bad file"; say which limit was hit.
    throw InputError(name, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                     "malformed YAML: nested deeper than the parser's limit (" + std::to_string(e.depth()) +
                         " levels of brackets or indentation)");
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.is_null() ? 0 : e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  CheckNoDuplicateKeys(root, name);
  auto file = std::make_shared<const std::string>(name);
  YamlReader reader(root, file, "");
  if (!root.IsMap()) reader.FailHere("the top level must be a mapping of keys to values");
  return reader;
}

YamlReader::YamlReader(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)),
      read_keys_(std::make_shared<std::set<std::string>>()) {}

std::filesystem::path YamlReader::Directory() const {
  return std::filesystem::path(*file_).parent_path();
}

int YamlReader::line() const {
  const YAML::Mark m = node_.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

bool YamlReader::Has(std::string_view key) const {
  return node_.IsMap() && node_[std::string(key)].IsDefined() && !node_[std::string(key)].IsNull();
}

YAML::Node YamlReader::Lookup(std::string_view key) const {
  if (!node_.IsMap()) FailHere("expected a mapping of keys to values");
  Mark(key);
  return node_[std::string(key)];
}

void YamlReader::Mark(std::string_view key) const { read_keys_->insert(std::string(key)); }

std::string YamlReader::KeyPath(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  return path_ + "." + std::string(key);
}

int YamlReader::LineOf(std::string_view key) const {
  if (node_.IsMap()) {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) {
        const YAML::Mark m = it->first.Mark();
        if (!m.is_null()) return m.line + 1;
      }
    }
  }
  return line();
}

void YamlReader::Fail(std::string_view key, const std::string& reason) const {
  throw InputError(*file_, LineOf(key), KeyPath(key), reason);
}

void YamlReader::FailHere(const std::string& reason) const { throw InputError(*file_, line(), path_, reason); }

template <typename T>
T YamlReader::As() const {
  if (!node_.IsScalar()) FailHere(std::string("expected ") + TypeName<T>());
  try {
    T value = node_.as<T>();
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value)) FailHere("expected a finite number, got '" + node_.Scalar() + "'");
      if (std::abs(value) > kMaxAbsNumber) {
        FailHere("absurd magnitude '" + node_.Scalar() + "': no quantity in these files exceeds 1e9 in magnitude");
      }
      if (value != 0 && std::fpclassify(value) == FP_SUBNORMAL) {
        FailHere("'" + node_.Scalar() + "' is below the smallest normal number; use 0 or a sensible value");
      }
    }
    return value;
  } catch (const YAML::Exception&) {
    FailHere(std::string("expected ") + TypeName<T>() + ", got '" + node_.Scalar() + "'");
  }
}

template <typename T>
std::optional<T> YamlReader::Optional(std::string_view key) const {
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  YamlReader child(n, file_, KeyPath(key));
  return child.As<T>();
}

template <typename T>
T YamlReader::Get(std::string_view key) const {
  std::optional<T> v = Optional<T>(key);
  if (!v) Fail(key, "required key is missing");
  return *v;
}

template <typename T>
T YamlReader::Get(std::string_view key, const T& fallback) const {
  std::optional<T> v = Optional<T>(key);
  return v ? *v : fallback;
}

#define SIMLOC_YAML_INSTANTIATE(T)                                                  \
  template T YamlReader::As<T>() const;                                             \
  template std::optional<T> YamlReader::Optional<T>(std::string_view) const;        \
  template T YamlReader::Get<T>(std::string_view) const;                            \
  template T YamlReader::Get<T>(std::string_view, const T&) const;
SIMLOC_YAML_INSTANTIATE(double)
SIMLOC_YAML_INSTANTIATE(int)
SIMLOC_YAML_INSTANTIATE(int64_t)
SIMLOC_YAML_INSTANTIATE(uint32_t)
SIMLOC_YAML_INSTANTIATE(uint64_t)
SIMLOC_YAML_INSTANTIATE(bool)
SIMLOC_YAML_INSTANTIATE(std::string)
#undef SIMLOC_YAML_INSTANTIATE

namespace {
// A number as a short text for messages (std::to_string prints 1e-6 as 0.000001 and 1e-9 as 0.000000).
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}
}  // namespace

double YamlReader::GetPositive(std::string_view key) const {
  const double v = Get<double>(key);
  if (!(v > 0)) Fail(key, "must be positive, got " + Num(v));
  return v;
}

double YamlReader::GetPositive(std::string_view key, double fallback) const {
  const double v = Get<double>(key, fallback);
  if (!(v > 0)) Fail(key, "must be positive, got " + Num(v));
  return v;
}

double YamlReader::GetNonNegative(std::string_view key, double fallback) const {
  const double v = Get<double>(key, fallback);
  if (!(v >= 0)) Fail(key, "must not be negative, got " + Num(v));
  return v;
}

double YamlReader::GetInRange(std::string_view key, double lo, double hi, double fallback) const {
  const double v = Get<double>(key, fallback);
  if (!(v >= lo && v <= hi)) {
    Fail(key, "must be in [" + Num(lo) + ", " + Num(hi) + "], got " + Num(v));
  }
  return v;
}

double YamlReader::GetInRange(std::string_view key, double lo, double hi) const {
  const std::optional<double> v = Optional<double>(key);
  if (!v) Fail(key, "required key is missing");
  return GetInRange(key, lo, hi, *v);
}

int YamlReader::GetIntInRange(std::string_view key, int lo, int hi, int fallback) const {
  const int v = Get<int>(key, fallback);
  if (v < lo || v > hi) {
    Fail(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
  }
  return v;
}

std::optional<Eigen::VectorXd> YamlReader::OptionalVector(std::string_view key, int length) const {
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  if (!n.IsSequence() || static_cast<int>(n.size()) != length) {
    Fail(key, "expected a list of " + std::to_string(length) + " numbers");
  }
  Eigen::VectorXd v(length);
  for (int i = 0; i < length; ++i) {
    YamlReader item(n[i], file_, KeyPath(key) + "[" + std::to_string(i) + "]");
    v[i] = item.As<double>();
  }
  return v;
}

Eigen::VectorXd YamlReader::GetVector(std::string_view key, int length) const {
  std::optional<Eigen::VectorXd> v = OptionalVector(key, length);
  if (!v) Fail(key, "required key is missing");
  return *v;
}

std::string YamlReader::GetEnum(std::string_view key, const std::vector<std::string>& allowed,
                                const std::string& fallback) const {
  const std::string v = Get<std::string>(key, fallback);
  for (const auto& a : allowed) {
    if (a == v) return v;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  Fail(key, "unknown value '" + v + "' (expected one of: " + list + ")");
}

YamlReader YamlReader::Child(std::string_view key) const {
  std::optional<YamlReader> c = OptionalChild(key);
  if (!c) Fail(key, "required key is missing");
  return *c;
}

std::optional<YamlReader> YamlReader::OptionalChild(std::string_view key) const {
  YAML::Node n = Lookup(key);
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  return YamlReader(n, file_, KeyPath(key));
}

std::vector<YamlReader> YamlReader::Items() const {
  if (!node_.IsSequence()) FailHere("expected a list");
  std::vector<YamlReader> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::string> YamlReader::Keys() const {
  if (!node_.IsMap()) FailHere("expected a mapping of keys to values");
  std::vector<std::string> keys;
  for (auto it = node_.begin(); it != node_.end(); ++it) keys.push_back(it->first.as<std::string>());
  return keys;
}

void YamlReader::Finish() const {
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (!read_keys_->count(key)) Fail(key, "unknown key");
  }
}

}  // namespace simloc::sim
