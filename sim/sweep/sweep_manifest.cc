#include "sim/sweep/sweep_manifest.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "localizer/common/atomic_file.h"
#include "localizer/common/input_error.h"
#include "sim/sweep/process_pool.h"

namespace simloc::sim {
namespace {
using nlohmann::json;
}

std::string Fnv1a64Hex(std::string_view bytes) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string FileFnv1a64Hex(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  return Fnv1a64Hex(ss.str());
}

SweepManifest MakeManifest(const SweepSpec& spec, const std::filesystem::path& base_dir, const Shard& shard,
                           int planned_runs) {
  SweepManifest m;
  m.sweep_name = spec.name;
  m.sweep_file = std::filesystem::absolute(spec.file);
  m.base_dir = std::filesystem::absolute(base_dir);
  m.sweep_hash = Fnv1a64Hex(spec.file_text);
  for (const auto& s : spec.scenarios) m.scenario_hashes.push_back({s.string(), FileFnv1a64Hex(s)});
  m.binary_path = SelfExecutable().string();
  m.binary_version = SIMLOC_VERSION;
  m.binary_hash = FileFnv1a64Hex(m.binary_path);
  m.shard = shard;
  m.planned_runs = planned_runs;
  return m;
}

void WriteManifest(const std::filesystem::path& dir, const SweepManifest& m) {
  json j = {{"format", "simloc-sweep-manifest"},
            {"format_version", 1},
            {"sweep", {{"name", m.sweep_name}, {"file", m.sweep_file.string()}, {"base_dir", m.base_dir.string()},
                       {"hash_fnv1a64", m.sweep_hash}}},
            {"scenarios", json::array()},
            {"binary", {{"path", m.binary_path}, {"version", m.binary_version}, {"hash_fnv1a64", m.binary_hash}}},
            {"shard", {{"index", m.shard.index}, {"count", m.shard.count}}},
            {"planned_runs", m.planned_runs},
            {"finished_runs", m.runs.size()},
            {"merged_from", m.merged_from},
            {"runs", json::array()}};
  for (const auto& [file, hash] : m.scenario_hashes) j["scenarios"].push_back({{"file", file}, {"hash_fnv1a64", hash}});
  for (const RunRecord& r : m.runs) {
    j["runs"].push_back({{"key", r.key}, {"configuration", r.configuration}, {"seed", r.seed},
                         {"outcome", RunOutcomeName(r.outcome)}, {"exit_code", r.exit_code},
                         {"signal", r.term_signal}, {"wall_s", r.wall_s}});
  }
  WriteFileAtomically(dir / "manifest.json", j.dump(2) + "\n");
}

std::optional<SweepManifest> ReadManifest(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "manifest.json";
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    const json j = json::parse(ss.str());
    if (j.at("format").get<std::string>() != "simloc-sweep-manifest") throw std::runtime_error("not a sweep manifest");
    SweepManifest m;
    m.sweep_name = j.at("sweep").at("name").get<std::string>();
    m.sweep_file = j.at("sweep").at("file").get<std::string>();
    m.base_dir = j.at("sweep").at("base_dir").get<std::string>();
    m.sweep_hash = j.at("sweep").at("hash_fnv1a64").get<std::string>();
    for (const json& s : j.at("scenarios")) {
      m.scenario_hashes.push_back({s.at("file").get<std::string>(), s.at("hash_fnv1a64").get<std::string>()});
    }
    m.binary_path = j.at("binary").at("path").get<std::string>();
    m.binary_version = j.at("binary").at("version").get<std::string>();
    m.binary_hash = j.at("binary").at("hash_fnv1a64").get<std::string>();
    m.shard = {j.at("shard").at("index").get<int>(), j.at("shard").at("count").get<int>()};
    m.planned_runs = j.at("planned_runs").get<int>();
    m.merged_from = j.at("merged_from").get<std::vector<std::string>>();
    for (const json& r : j.at("runs")) {
      RunRecord rec;
      rec.key = r.at("key").get<std::string>();
      rec.configuration = r.at("configuration").get<std::string>();
      rec.seed = r.at("seed").get<uint64_t>();
      rec.outcome = RunOutcomeFromName(r.at("outcome").get<std::string>()).value_or(RunOutcome::kCrash);
      rec.exit_code = r.at("exit_code").get<int>();
      rec.term_signal = r.at("signal").get<int>();
      rec.wall_s = r.at("wall_s").get<double>();
      m.runs.push_back(rec);
    }
    return m;
  } catch (const std::exception& e) {
    throw InputError(file.string(), 0, "", std::string("not a readable sweep manifest: ") + e.what());
  }
}

std::string CheckSameSweep(const std::filesystem::path& dir, const SweepManifest& e, const SweepManifest& w) {
  const std::string where = (dir / "manifest.json").string();
  if (e.sweep_hash != w.sweep_hash) {
    throw InputError(where, 0, "sweep.hash_fnv1a64",
                     dir.string() + " holds the results of another sweep file (" + e.sweep_file.string() + ", hash " +
                         e.sweep_hash + "; this one is " + w.sweep_hash + "): use another --out folder");
  }
  if (e.scenario_hashes != w.scenario_hashes) {
    throw InputError(where, 0, "scenarios",
                     "the scenario files changed since these results were made: use another --out folder");
  }
  if (e.shard.index != w.shard.index || e.shard.count != w.shard.count) {
    throw InputError(where, 0, "shard",
                     dir.string() + " holds shard " + std::to_string(e.shard.index) + "/" +
                         std::to_string(e.shard.count) + ", not " + std::to_string(w.shard.index) + "/" +
                         std::to_string(w.shard.count));
  }
  if (e.binary_hash != w.binary_hash) {
    return "the simloc binary differs from the one that made the earlier runs (" + e.binary_version + ", " +
           e.binary_hash + " -> " + w.binary_version + ", " + w.binary_hash + ")";
  }
  return "";
}

}  // namespace simloc::sim
