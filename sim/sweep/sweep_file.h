// SweepSpec: one sweep file (scenarios/sweeps/*.yaml, format in docs/sweeps.md and docs/formats.md) as typed,
// validated data: the scenarios, the configurations (every combination of the `grid:` values, times each
// entry of `configurations:`, times each scenario), the seeds, the per-run timeout, the metrics, curves and
// histograms to collect from each run's metrics.json, the comparisons to test and the bounds the sweep must
// meet. Parsed strictly (unknown keys are errors with file, line and key: exit 2).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/common/yaml_overrides.h"

namespace simloc::sim {

// One value path into metrics.json: dotted keys, `[]` once marking a list whose items are all taken
// ("per_update[].convergence_rate"), `[i]` one item.
struct MetricSpec {
  std::string name;
  std::string path;
  int line = 0;
};

struct SweepConfiguration {
  std::string id;    // "c000", "c001", ...: stable folder and column names, in file order
  std::string name;  // readable: "office_global_fast localizer.particles=1000"
  std::filesystem::path scenario;
  std::string scenario_name;             // the scenario file's stem
  std::string entry_name;                // the `configurations:` entry's name (empty without that list)
  std::vector<YamlOverride> settings;    // the entry's `set:`, then the grid's values, in order
};

struct ComparisonSpec {
  std::size_t a = 0, b = 0;  // configuration indices
  std::string metric;        // a name from `metrics:`
  bool welch = true, mann_whitney = true;
  int line = 0;
};

// A bound the sweep must meet, for every configuration or the one named.
struct BoundSpec {
  std::optional<std::size_t> configuration;
  std::optional<int> min_successes;
  std::optional<double> min_success_rate;
  std::string metric;  // with mean_at_most / mean_at_least
  std::optional<double> mean_at_most, mean_at_least;
  std::string text;  // as written, for reports
  int line = 0;
};

struct SweepSpec {
  std::string name;
  std::filesystem::path file;
  std::string file_text;  // the bytes hashed into the manifest
  std::vector<std::filesystem::path> scenarios;
  std::vector<std::string> grid_keys;  // the swept keys, for the plots' x axes
  std::vector<SweepConfiguration> configurations;
  std::vector<uint64_t> seeds;
  double timeout_s = 3600;
  std::vector<MetricSpec> metrics, curves, histograms;
  std::vector<ComparisonSpec> comparisons;
  std::vector<BoundSpec> bounds;
};

// `base_dir` stands in for the file's folder when resolving scenario paths (merge reads a copy of the file).
SweepSpec LoadSweep(const std::filesystem::path& file, std::optional<std::filesystem::path> base_dir = {});
SweepSpec LoadSweepFromString(const std::string& text, const std::string& name,
                              const std::filesystem::path& base_dir);

// "1-10", "1-3,7,11-15": throws InputError(file, line, key) on bad syntax.
std::vector<uint64_t> ParseSeedList(const std::string& text, const std::string& file, int line, const std::string& key);

// The text of an override value as passed to `simloc run --set`: the scalar itself when YAML reads it back
// unchanged as a plain scalar, else double-quoted.
std::string OverrideValueText(const std::string& scalar);

// The value of one setting key in a configuration, or empty when it does not set the key.
std::string SettingValue(const SweepConfiguration& c, const std::string& key_path);

}  // namespace simloc::sim
