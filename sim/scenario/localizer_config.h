// LocalizerConfig: a scenario's `localizer:` and `expect:` sections as typed, validated data (format:
// docs/localizer.md). `localizer:` names the map (a map file, or a map built from the scenario's world and
// cached), the algorithm (passive MCL with a fixed tilt or a tilt sweep, active MCL, COAG, coarse-to-fine, Mixture MCL), the particle count, the
// initialisation (tracking around the start pose or global over a region), the noise parameters and the
// attitude source. `expect:` lists checks on the run's metrics ({max: X}, {min: X} or {equals: B}). Both are
// parsed strictly: unknown keys, wrong types and out-of-range values throw InputError with file, line and key.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "localizer/coag/coag_features.h"
#include "localizer/mcl/active_tilt_policy.h"
#include "localizer/mcl/localizer_factory.h"
#include "localizer/mcl/mcl_localizer.h"
#include "sim/scenario/scenario.h"
#include "sim/common/yaml_reader.h"

namespace simloc::sim {

struct MapSpec {
  std::filesystem::path file;  // a map file; empty when built
  std::string kind = "mls";    // build: mls | elevation
  std::string source = "geometry";  // build: geometry | aerial | scans
  double cell_m = 0.1;
  // build: the world file the map is built from; empty: the scenario's own world. Another world's map is the
  // wrong-map health test (the localizer should say it is lost).
  std::filesystem::path world_file;
  // build, source scans: the mapping scenario whose run's scans make the map (sim/evaluation/scan_map.h).
  std::filesystem::path mapping_scenario_file;
  std::filesystem::path cache_dir;  // build: where built maps are cached
};

struct LocalizerConfig {
  MapSpec map;
  MclParams mcl;  // T_world_base_init is the scenario's start pose; seeds derive from the scenario seed
  std::string beam_preset = "mls";  // mls | coag (which defaults the noise.beam keys start from)
  // The LocalizerSpec algorithm from algorithm.kind: passive -> "mcl"; active -> "active_mcl" with `active`
  // (laser geometry from the robot file); coag -> "coag" with `coag`; c2f -> "c2f" (camera place recognition)
  // with `c2f`; mixture -> "mixture" (Mixture MCL) with `mixture`.
  std::string algorithm = "mcl";
  ActiveTiltParams active;
  CoagParams coag;
  CoarseToFineParams c2f;
  MixtureParams mixture;
};

// Folder where relative place database paths (algorithm.c2f.database) are looked up: $SIMLOC_PLACE_CACHE,
// else <data dir>/build/place_cache.
std::filesystem::path DefaultPlaceCacheDir();

// One `expect:` entry: metric name, comparison and threshold.
struct Expectation {
  std::string metric;  // e.g. position_error_mean_m
  enum class Op { kMax, kMin, kEquals };
  Op op = Op::kMax;
  double value = 0.0;        // kMax / kMin
  bool equals_value = false; // kEquals (boolean metrics)
  std::string file;
  int line = 0;
};

// Metric names `expect:` understands, with whether they are boolean.
const std::vector<std::pair<std::string, bool>>& KnownExpectationMetrics();

// Default folder for built maps: $SIMLOC_MAP_CACHE, else <data dir>/build/map_cache.
std::filesystem::path DefaultMapCacheDir();

// The vertical noise of the aerial survey map (sim/mapping AerialSurveyParams::height_noise_sigma_m; a test
// keeps the two equal): on `build: {kind: elevation, source: aerial}` the global init's drivable-ground test
// allows 3 sigma of it in its step and slope limits.
inline constexpr double kAerialHeightNoiseSigmaM = 0.15;
LocalizerConfig ParseLocalizerConfig(const YamlReader& section, const Scenario& scenario);
std::vector<Expectation> ParseExpectations(const YamlReader& section);

}  // namespace simloc::sim
