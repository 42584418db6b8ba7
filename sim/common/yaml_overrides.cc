#include "sim/common/yaml_overrides.h"

#include <cctype>
#include <fstream>
#include <sstream>

namespace simloc::sim {

std::vector<std::string> SplitYamlKeyPath(const std::string& key_path, const std::string& origin) {
  std::vector<std::string> parts;
  std::string current;
  auto bad = [&](const std::string& why) -> void {
    throw InputError(origin, 0, key_path, "bad key path: " + why);
  };
  auto flush_key = [&] {
    if (current.empty()) bad("empty key (a leading, trailing or doubled '.')");
    parts.push_back(current);
    current.clear();
  };
  for (std::size_t i = 0; i < key_path.size(); ++i) {
    const char c = key_path[i];
    if (c == '.') {
      if (!current.empty()) flush_key();
      else if (parts.empty() || parts.back()[0] != '[') bad("empty key (a leading, trailing or doubled '.')");
    } else if (c == '[') {
      if (!current.empty()) flush_key();
      if (parts.empty()) bad("an index needs a list key before it");
      const std::size_t close = key_path.find(']', i);
      if (close == std::string::npos || close == i + 1) bad("unclosed or empty '[]'");
      const std::string digits = key_path.substr(i + 1, close - i - 1);
      for (char d : digits) {
        if (!std::isdigit(static_cast<unsigned char>(d))) bad("index '" + digits + "' is not a number");
      }
      parts.push_back("[" + digits + "]");
      i = close;
      if (i + 1 < key_path.size() && key_path[i + 1] != '.' && key_path[i + 1] != '[') bad("'.' expected after ']'");
    } else if (c == ']' || c == '=' || std::isspace(static_cast<unsigned char>(c))) {
      bad(std::string("unexpected '") + c + "'");
    } else {
      current += c;
    }
  }
  if (!current.empty()) flush_key();
  if (parts.empty()) bad("empty");
  if (!key_path.empty() && key_path.back() == '.') bad("empty key (a leading, trailing or doubled '.')");
  return parts;
}

YamlOverride ParseYamlOverride(const std::string& text, const std::string& origin) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) throw InputError(origin, 0, text, "expected KEY.PATH=VALUE");
  YamlOverride o{text.substr(0, eq), text.substr(eq + 1)};
  SplitYamlKeyPath(o.key_path, origin);
  try {
    YAML::Load(o.value_yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(origin, 0, o.key_path, "value '" + o.value_yaml + "' is not YAML: " + e.msg);
  }
  return o;
}

void ApplyYamlOverrides(YAML::Node root, const std::vector<YamlOverride>& overrides, const std::string& file) {
  for (const YamlOverride& o : overrides) {
    const std::vector<std::string> parts = SplitYamlKeyPath(o.key_path);
    YAML::Node value;
    try {
      value = YAML::Load(o.value_yaml);
    } catch (const YAML::Exception& e) {
      throw InputError(file, 0, o.key_path, "value '" + o.value_yaml + "' is not YAML: " + e.msg);
    }
    // Walk with fresh handles: YAML::Node assignment would rebind, so descend by re-indexing from a parent.
    YAML::Node node = root;
    std::string walked;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string& part = parts[i];
      const bool last = i + 1 == parts.size();
      const int line = node.Mark().is_null() ? 0 : node.Mark().line + 1;
      if (part[0] == '[') {
        const std::size_t index = std::stoul(part.substr(1, part.size() - 2));
        if (!node.IsSequence()) {
          throw InputError(file, line, walked, "--set " + o.key_path + ": '" + walked + "' is not a list");
        }
        if (index >= node.size()) {
          throw InputError(file, line, walked,
                           "--set " + o.key_path + ": index " + std::to_string(index) + " is past the list's " +
                               std::to_string(node.size()) + " items");
        }
        walked += part;
        if (last) {
          node[index] = value;
        } else {
          YAML::Node child = node[index];
          node.reset(child);
        }
        continue;
      }
      if (!node.IsMap() && !node.IsNull()) {
        throw InputError(file, line, walked,
                         "--set " + o.key_path + ": '" + (walked.empty() ? "the top level" : walked) +
                             "' is " + (node.IsSequence() ? "a list (index it with [i])" : "a value") +
                             ", not a mapping of keys");
      }
      walked += (walked.empty() ? "" : ".") + part;
      if (last) {
        node[part] = value;
      } else {
        if (!node[part].IsDefined() || node[part].IsNull()) node[part] = YAML::Node(YAML::NodeType::Map);
        YAML::Node child = node[part];
        node.reset(child);
      }
    }
  }
}

std::string YamlScalarText(const std::string& scalar) {
  bool plain = !scalar.empty();
  try {
    const YAML::Node n = YAML::Load(scalar);
    plain = plain && n.IsScalar() && n.Scalar() == scalar && scalar.find_first_of("\"'#:{}[],&*!|>%@`\n") == std::string::npos;
  } catch (const YAML::Exception&) {
    plain = false;
  }
  if (plain) return scalar;
  std::string q = "\"";
  for (char c : scalar) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

YamlReader LoadYamlFileWithOverrides(const std::filesystem::path& path, const std::vector<YamlOverride>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), 0, "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  YamlReader reader = YamlReader::LoadString(ss.str(), path.string());
  // Re-parse into a tree we hold (YamlReader keeps its node private); the same text gives the same marks.
  YAML::Node root = YAML::Load(ss.str());
  ApplyYamlOverrides(root, overrides, path.string());
  return YamlReader(root, std::make_shared<const std::string>(path.string()), "");
}

}  // namespace simloc::sim
