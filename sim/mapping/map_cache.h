// Map cache: builds a localizer map of a world once and keeps it on disk (and shared in-process), keyed by an
// FNV-1a 64 hash of the world's files (the world and every world it includes), the build parameters and the
// builder version, so a changed world or parameter never reuses a stale map. `simloc run`, the benchmarks and
// `simloc map` all use this one cache. Heightmap images a world file names are not part of the key.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "localizer/map/map.h"

namespace simloc::sim {

struct WorldDescription;

// The bytes a cache key is made of for a world read from `files` (WorldDescription::source_files or
// WorldSourceFiles): each file's size and contents, so editing an included world changes the key too.
std::string WorldFilesKeyBytes(const std::vector<std::filesystem::path>& files);

// The one map cache. Key: the bytes of the world's files (world.source_files; the world's name for a world
// built in code), kind, source, cell size, seed (aerial errors) and the builder version. A damaged cache file
// is rebuilt; a cache that cannot be written is a warning on `log` (may be null), not an error. Maps are
// shared in-process. Throws InputError for an impossible request (unknown kind or source, mls from aerial,
// scans, cell <= 0).
std::shared_ptr<const Map> LoadOrBuildMap(const WorldDescription& world, const std::string& kind,
                                          const std::string& source, double cell_m,
                                          const std::filesystem::path& cache_dir, uint64_t seed = 0,
                                          std::ostream* log = nullptr);
std::filesystem::path MapCachePath(const WorldDescription& world, const std::string& kind, const std::string& source,
                                   double cell_m, const std::filesystem::path& cache_dir, uint64_t seed = 0);

// The same for a world file, loading the world only when the map has to be built.
std::shared_ptr<const Map> LoadOrBuildMap(const std::filesystem::path& world_file, const std::string& kind,
                                          const std::string& source, double cell_m,
                                          const std::filesystem::path& cache_dir, uint64_t seed = 0,
                                          std::ostream* log = nullptr);
std::filesystem::path MapCachePath(const std::filesystem::path& world_file, const std::string& kind,
                                   const std::string& source, double cell_m, const std::filesystem::path& cache_dir,
                                   uint64_t seed = 0);

// A map another builder makes (the map from a mapping run's scans, sim/evaluation/scan_map.h), cached as
// <cache_dir>/<file_stem>_<FNV-1a of key_bytes and the builder version>.slmap, loaded, rebuilt when damaged and
// shared in-process like the maps above. key_bytes must hold every input the map depends on.
std::shared_ptr<const Map> LoadOrBuildMapByKey(const std::string& file_stem, const std::string& key_bytes,
                                               const std::filesystem::path& cache_dir, std::ostream* log,
                                               const std::function<std::unique_ptr<Map>()>& build);

// Builds without the cache.
std::unique_ptr<Map> BuildMap(const WorldDescription& world, const std::string& kind, const std::string& source,
                              double cell_m, uint64_t seed = 0, int threads = 0);
std::unique_ptr<Map> BuildMapFromWorldFile(const std::filesystem::path& world_file, const std::string& kind,
                                           const std::string& source, double cell_m, uint64_t seed = 0,
                                           int threads = 0);

}  // namespace simloc::sim
