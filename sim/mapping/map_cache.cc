// Map cache: content-keyed build-once storage of world maps (see map_cache.h).
#include "sim/mapping/map_cache.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <iterator>
#include <map>
#include <mutex>
#include <sstream>

#include "localizer/common/input_error.h"
#include "localizer/map/map_io.h"
#include "sim/mapping/map_builder.h"
#include "sim/world/world_loader.h"
#include "sim/world/world_description.h"
#include "sim/world/world_raycaster.h"

namespace simloc::sim {
namespace {

// Bump when a builder changes what it produces, so old cache files are not reused.
// 3: aerial survey with smoothed edges, 0.15 m noise; 4: MLS by majority of sub-cell probes; 5: MLS face boxes
// (the key of every map kind changes; the elevation maps are built as in 4).
constexpr int kBuilderVersion = 5;

uint64_t Fnv1a64(const std::string& bytes, uint64_t h = 0xcbf29ce484222325ull) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

void CheckRequest(const std::string& kind, const std::string& source, double cell_m) {
  const std::string where = "<map request>";
  if (kind != "mls" && kind != "elevation")
    throw InputError(where, 0, "kind", "unknown map kind '" + kind + "' (mls | elevation)");
  if (source != "geometry" && source != "aerial" && source != "scans")
    throw InputError(where, 0, "source", "unknown map source '" + source + "' (geometry | aerial | scans)");
  if (kind == "mls" && source == "aerial")
    throw InputError(where, 0, "source", "an aerial survey sees only the highest surface: use kind elevation");
  if (source == "scans")
    throw InputError(where, 0, "source",
                     "maps from scans need a mapping run: build one with `simloc map build WORLD --kind mls --source "
                     "scans --scenario S --out FILE` and name that file in the scenario");
  if (!(cell_m > 0) || !std::isfinite(cell_m))
    throw InputError(where, 0, "cell_m", "cell size must be > 0, got " + std::to_string(cell_m));
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot read the world file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

std::string WorldFilesKeyBytes(const std::vector<std::filesystem::path>& files) {
  std::string bytes;
  for (const auto& file : files) {
    const std::string contents = ReadFile(file);
    bytes += std::to_string(contents.size()) + ":" + contents;
  }
  return bytes;
}

std::unique_ptr<Map> BuildMap(const WorldDescription& world, const std::string& kind, const std::string& source,
                              double cell_m, uint64_t seed, int threads) {
  CheckRequest(kind, source, cell_m);
  const WorldRaycaster caster(world);
  if (kind == "mls") {
    GeometryMlsParams params;
    params.cell_m = cell_m;
    return std::make_unique<MlsMap>(BuildMlsFromGeometry(caster, params, threads));
  }
  AerialSurveyParams params = source == "aerial" ? AerialSurveyParams{} : AerialSurveyParams::Exact();
  params.cell_m = cell_m;
  params.seed = seed;
  return std::make_unique<ElevationMap>(BuildAerialElevationMap(caster, params, threads));
}

std::unique_ptr<Map> BuildMapFromWorldFile(const std::filesystem::path& world_file, const std::string& kind,
                                           const std::string& source, double cell_m, uint64_t seed, int threads) {
  CheckRequest(kind, source, cell_m);
  return BuildMap(LoadWorld(world_file), kind, source, cell_m, seed, threads);
}

namespace {

std::filesystem::path CachePath(const std::string& name, const std::string& world_key_bytes, const std::string& kind,
                                const std::string& source, double cell_m, const std::filesystem::path& cache_dir,
                                uint64_t seed) {
  CheckRequest(kind, source, cell_m);
  std::ostringstream params;
  params.precision(17);
  params << "v" << kBuilderVersion << " " << kind << " " << source << " " << cell_m << " " << seed;
  const uint64_t h = Fnv1a64(params.str(), Fnv1a64(world_key_bytes));
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h));
  char cell[32];
  std::snprintf(cell, sizeof(cell), "%gm", cell_m);
  return cache_dir / (name + "_" + kind + "_" + source + "_" + cell + "_" + hex + ".slmap");
}

std::string WorldKeyBytes(const WorldDescription& world) {
  return world.source_files.empty() ? "world built in code: " + world.name : WorldFilesKeyBytes(world.source_files);
}

template <typename BuildFn>
std::shared_ptr<const Map> LoadOrBuild(const std::filesystem::path& path, const std::filesystem::path& cache_dir,
                                       std::ostream* log, const BuildFn& build) {
  // Several localizers in one process share one copy.
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const Map>> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = loaded.find(path.string()); it != loaded.end())
    if (auto map = it->second.lock()) return map;
  std::shared_ptr<const Map> map;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    try {
      map = LoadMap(path);
    } catch (const InputError& e) {
      if (log) *log << "warning: rebuilding the damaged cached map: " << e.what() << "\n";
      map = nullptr;
    }
  }
  if (!map) {
    if (log) *log << "building " << path.filename().string() << " into " << cache_dir.string() << "\n";
    std::unique_ptr<Map> built = build();
    std::filesystem::create_directories(cache_dir, ec);
    try {
      SaveMap(*built, path);
    } catch (const std::exception& e) {
      if (log) *log << "warning: could not cache the map: " << e.what() << "\n";
    }
    map = std::move(built);
  }
  loaded[path.string()] = map;
  return map;
}

}  // namespace

std::filesystem::path MapCachePath(const WorldDescription& world, const std::string& kind, const std::string& source,
                                   double cell_m, const std::filesystem::path& cache_dir, uint64_t seed) {
  return CachePath(world.name, WorldKeyBytes(world), kind, source, cell_m, cache_dir, seed);
}

std::filesystem::path MapCachePath(const std::filesystem::path& world_file, const std::string& kind,
                                   const std::string& source, double cell_m, const std::filesystem::path& cache_dir,
                                   uint64_t seed) {
  return CachePath(world_file.stem().string(), WorldFilesKeyBytes(WorldSourceFiles(world_file)), kind, source, cell_m,
                   cache_dir, seed);
}

std::shared_ptr<const Map> LoadOrBuildMap(const WorldDescription& world, const std::string& kind,
                                          const std::string& source, double cell_m,
                                          const std::filesystem::path& cache_dir, uint64_t seed, std::ostream* log) {
  const std::filesystem::path path = MapCachePath(world, kind, source, cell_m, cache_dir, seed);
  return LoadOrBuild(path, cache_dir, log, [&] { return BuildMap(world, kind, source, cell_m, seed); });
}

std::shared_ptr<const Map> LoadOrBuildMap(const std::filesystem::path& world_file, const std::string& kind,
                                          const std::string& source, double cell_m,
                                          const std::filesystem::path& cache_dir, uint64_t seed, std::ostream* log) {
  const std::filesystem::path path = MapCachePath(world_file, kind, source, cell_m, cache_dir, seed);
  return LoadOrBuild(path, cache_dir, log,
                     [&] { return BuildMapFromWorldFile(world_file, kind, source, cell_m, seed); });
}

std::shared_ptr<const Map> LoadOrBuildMapByKey(const std::string& file_stem, const std::string& key_bytes,
                                               const std::filesystem::path& cache_dir, std::ostream* log,
                                               const std::function<std::unique_ptr<Map>()>& build) {
  const uint64_t h = Fnv1a64("v" + std::to_string(kBuilderVersion), Fnv1a64(key_bytes));
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h));
  return LoadOrBuild(cache_dir / (file_stem + "_" + hex + ".slmap"), cache_dir, log, build);
}

}  // namespace simloc::sim
