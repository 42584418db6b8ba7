// DIR/manifest.json of a sweep: which sweep file (its FNV-1a 64 hash, its folder for scenario paths), the hashes
// of the scenario files it runs, the simloc binary (version and hash), the shard, and every finished run's
// seed and outcome. A folder whose manifest names another sweep file (or other scenario files, or another
// shard) is refused, so results of different sweeps never mix. The manifest is rewritten atomically after
// each run; each run's own record (DIR/records/KEY.json) is what makes it count.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/sweep/run_record.h"
#include "sim/sweep/sweep_file.h"
#include "sim/sweep/sweep_plan.h"

namespace simloc::sim {

// FNV-1a 64 of the bytes, as 16 hex digits (a fingerprint to tell files apart, not a security hash).
std::string Fnv1a64Hex(std::string_view bytes);
std::string FileFnv1a64Hex(const std::filesystem::path& file);  // "" when unreadable

struct SweepManifest {
  std::string sweep_name;
  std::filesystem::path sweep_file;  // absolute, as given to the first run
  std::filesystem::path base_dir;    // folder the scenario paths are relative to
  std::string sweep_hash;
  std::vector<std::pair<std::string, std::string>> scenario_hashes;  // file, hash
  std::string binary_path, binary_version, binary_hash;
  Shard shard;
  int planned_runs = 0;
  std::vector<std::string> merged_from;  // shard folders, for a merged result
  std::vector<RunRecord> runs;           // finished runs (metrics left out of the manifest)
};

SweepManifest MakeManifest(const SweepSpec& spec, const std::filesystem::path& base_dir, const Shard& shard,
                           int planned_runs);
void WriteManifest(const std::filesystem::path& dir, const SweepManifest& m);
// nullopt when DIR has no manifest.json; throws InputError for a malformed one.
std::optional<SweepManifest> ReadManifest(const std::filesystem::path& dir);

// Throws InputError (exit 2) when `existing` belongs to another sweep file, other scenario files or another
// shard than `wanted`; returns a warning ("" if none) when only the binary differs.
std::string CheckSameSweep(const std::filesystem::path& dir, const SweepManifest& existing, const SweepManifest& wanted);

}  // namespace simloc::sim
