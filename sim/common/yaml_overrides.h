// YamlOverride: one `key.path=value` change to a YAML file before it is parsed (`simloc run --set`, and the
// sweeps' configurations). The value is YAML text (`1000`, `true`, `[1, 2]`, `{a: 1}`); the path is dotted
// keys with optional `[i]` indices into existing lists (`objects[3].size`). Applying it replaces the value
// node (so errors about an existing key keep that key's line in the file) or adds the key, creating missing
// mappings on the way; the file's own strict parser then checks the result like any input, so an unknown
// key is an error naming it (exit 2).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/common/yaml_reader.h"

namespace simloc::sim {

struct YamlOverride {
  std::string key_path;    // "localizer.particles"
  std::string value_yaml;  // "1000"
};

// Parses "key.path=value"; throws InputError (file `origin`, e.g. "--set") for a missing '=', an empty or
// malformed path, or a value that is not YAML.
YamlOverride ParseYamlOverride(const std::string& text, const std::string& origin = "--set");

// The dotted path split into keys and indices: "a.b[2].c" -> {"a", "b", "[2]", "c"}. Throws like above.
std::vector<std::string> SplitYamlKeyPath(const std::string& key_path, const std::string& origin = "--set");

// Applies the overrides in order to `root` (a mapping). Throws InputError naming `file` and the key when a path
// runs through a scalar, indexes a non-list or runs past a list's end.
void ApplyYamlOverrides(YAML::Node root, const std::vector<YamlOverride>& overrides, const std::string& file);

// A scalar as YAML text for an override value: itself when YAML reads it back unchanged as a plain scalar,
// else double-quoted ("a: b" -> "\"a: b\"").
std::string YamlScalarText(const std::string& scalar);

// YamlReader::LoadFile, then the overrides applied to the loaded tree.
YamlReader LoadYamlFileWithOverrides(const std::filesystem::path& path, const std::vector<YamlOverride>& overrides);

}  // namespace simloc::sim
