// World loader: parses a world YAML file (format in docs/formats.md, "World files") into the one plain
// WorldDescription. Composite objects (tree, building, bridge, wall, pole, ramp, desk, shelf, cabinet,
// poster) and scatter directives are expanded here into primitives, terrain is always turned into a
// Heightfield, so every consumer downstream sees only boxes, cylinders, spheres, capsules and one grid.
// Strict: unknown keys, wrong types, bad sizes, unknown materials/kinds and missing files throw InputError.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/world/world_description.h"
#include "sim/common/yaml_reader.h"

namespace simloc::sim {

// Loads and expands a world file; relative file names inside it (heightmaps) are taken relative to it.
WorldDescription LoadWorld(const std::filesystem::path& file);

// Same, from text; `name` stands in for the file name in errors. Relative heightmap paths are taken
// relative to the directory part of `name` (the current directory when it has none).
WorldDescription LoadWorldFromString(const std::string& yaml, const std::string& name);

// The world file and every world it includes through `include:`, outermost first, without expanding anything
// (cheap: for cache keys). Throws InputError like LoadWorld for missing files and include cycles.
std::vector<std::filesystem::path> WorldSourceFiles(const std::filesystem::path& file);

// Applies a `lighting:` mapping (sun_direction, sun_color, ambient, sky_zenith, sky_horizon; any subset) over
// `lighting`. Worlds use it for their own section and scenarios to override the world's light.
void ApplyLighting(Lighting& lighting, const YamlReader& section);

}  // namespace simloc::sim
