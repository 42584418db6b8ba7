// Map cache: builds a localizer map from a world file once and keeps it on disk (and shared in-process), keyed
// by an FNV-1a 64 hash of the world file's bytes, the build parameters and the builder version, so a changed
// world or parameter never reuses a stale map. Heightmap images a world file names are not part of the key.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "localizer/map.h"

namespace simloc::sim {

// kind: "mls" | "elevation"; source: "geometry" (exact truth; for elevation the error-free aerial survey),
// "aerial" (elevation only: the default inaccurate aerial survey, seeded by `seed`), "scans" (not buildable
// here: it needs a scenario's mapping run; build it with `simloc map build --source scans`). Throws InputError
// for unknown or unsupported combinations and bad cell sizes.
// The bytes a cache key is made of for a world read from `files` (WorldDescription::source_files or
// WorldSourceFiles): each file's size and contents, so editing an included world changes the key too.
std::string WorldFilesKeyBytes(const std::vector<std::filesystem::path>& files);

std::shared_ptr<const Map> LoadOrBuildMap(const std::filesystem::path& world_file, const std::string& kind,
                                          const std::string& source, double cell_m,
                                          const std::filesystem::path& cache_dir, uint64_t seed = 0);

// The file LoadOrBuildMap uses for these arguments (for tools and tests).
std::filesystem::path MapCachePath(const std::filesystem::path& world_file, const std::string& kind,
                                   const std::string& source, double cell_m, const std::filesystem::path& cache_dir,
                                   uint64_t seed = 0);

// Builds the map these arguments describe without the cache (threads <= 0: all cores).
std::unique_ptr<Map> BuildMapFromWorldFile(const std::filesystem::path& world_file, const std::string& kind,
                                           const std::string& source, double cell_m, uint64_t seed = 0,
                                           int threads = 0);

}  // namespace simloc::sim
