#include "sim/sweep/run_record.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace simloc::sim {
namespace {

using nlohmann::json;

// Descends `j` along `path` ("a.b[2].c", "per_update[].x" with `[]` expanded into every item).
void Collect(const json& j, const std::vector<std::string>& parts, std::size_t i, std::vector<const json*>& out) {
  if (i == parts.size()) {
    out.push_back(&j);
    return;
  }
  const std::string& p = parts[i];
  if (p == "[]") {
    if (!j.is_array()) return;
    for (const json& item : j) Collect(item, parts, i + 1, out);
  } else if (p[0] == '[') {
    const std::size_t index = std::stoul(p.substr(1, p.size() - 2));
    if (j.is_array() && index < j.size()) Collect(j[index], parts, i + 1, out);
  } else if (j.is_object() && j.contains(p)) {
    Collect(j[p], parts, i + 1, out);
  }
}

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::string current;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      if (!current.empty()) parts.push_back(current);
      current.clear();
    } else if (c == '[') {
      if (!current.empty()) parts.push_back(current);
      current.clear();
      const std::size_t close = path.find(']', i);
      parts.push_back(path.substr(i, close - i + 1));
      i = close;
    } else {
      current += c;
    }
  }
  if (!current.empty()) parts.push_back(current);
  return parts;
}

std::optional<double> Number(const json& j) {
  if (j.is_boolean()) return j.get<bool>() ? 1.0 : 0.0;
  if (j.is_number()) {
    const double v = j.get<double>();
    if (std::isfinite(v)) return v;
  }
  return std::nullopt;
}

}  // namespace

const char* RunOutcomeName(RunOutcome o) {
  switch (o) {
    case RunOutcome::kSuccess: return "success";
    case RunOutcome::kFailed: return "failed";
    case RunOutcome::kBadInput: return "bad_input";
    case RunOutcome::kCrash: return "crash";
    case RunOutcome::kTimeout: return "timeout";
  }
  return "?";
}

std::optional<RunOutcome> RunOutcomeFromName(const std::string& name) {
  for (RunOutcome o : {RunOutcome::kSuccess, RunOutcome::kFailed, RunOutcome::kBadInput, RunOutcome::kCrash,
                       RunOutcome::kTimeout}) {
    if (name == RunOutcomeName(o)) return o;
  }
  return std::nullopt;
}

RunOutcome OutcomeFromStatus(int exit_code, int term_signal, bool timed_out) {
  if (timed_out) return RunOutcome::kTimeout;
  if (term_signal != 0) return RunOutcome::kCrash;
  switch (exit_code) {
    case 0: return RunOutcome::kSuccess;
    case 1: return RunOutcome::kFailed;
    case 2: return RunOutcome::kBadInput;
    default: return RunOutcome::kCrash;
  }
}

void ExtractRunValues(const std::string& text, const SweepSpec& spec, RunRecord& record) {
  json j;
  if (!text.empty()) {
    try {
      j = json::parse(text);
    } catch (const json::exception& e) {
      throw std::runtime_error(std::string("metrics.json is not JSON: ") + e.what());
    }
  }
  for (const MetricSpec& m : spec.metrics) {
    std::vector<const json*> hits;
    if (!text.empty()) Collect(j, SplitPath(m.path), 0, hits);
    record.metrics[m.name] = hits.size() == 1 ? Number(*hits[0]) : std::nullopt;
  }
  for (const auto* list : {&spec.curves, &spec.histograms}) {
    for (const MetricSpec& m : *list) {
      std::vector<const json*> hits;
      if (!text.empty()) Collect(j, SplitPath(m.path), 0, hits);
      std::vector<double>& values = record.series[m.name];
      values.clear();
      for (const json* h : hits) {
        if (const auto v = Number(*h)) values.push_back(*v);
      }
    }
  }
}

std::string RunRecordJson(const RunRecord& r) {
  json j = {{"key", r.key},
            {"configuration", r.configuration},
            {"seed", r.seed},
            {"outcome", RunOutcomeName(r.outcome)},
            {"exit_code", r.exit_code},
            {"signal", r.term_signal},
            {"wall_s", r.wall_s},
            {"metrics", json::object()},
            {"series", json::object()}};
  for (const auto& [name, v] : r.metrics) j["metrics"][name] = v ? json(*v) : json(nullptr);
  for (const auto& [name, v] : r.series) j["series"][name] = v;
  return j.dump(1) + "\n";
}

RunRecord ParseRunRecord(const std::string& text, const std::string& origin) {
  try {
    const json j = json::parse(text);
    RunRecord r;
    r.key = j.at("key").get<std::string>();
    r.configuration = j.at("configuration").get<std::string>();
    r.seed = j.at("seed").get<uint64_t>();
    const auto o = RunOutcomeFromName(j.at("outcome").get<std::string>());
    if (!o) throw std::runtime_error("unknown outcome");
    r.outcome = *o;
    r.exit_code = j.at("exit_code").get<int>();
    r.term_signal = j.at("signal").get<int>();
    r.wall_s = j.at("wall_s").get<double>();
    for (const auto& [name, v] : j.at("metrics").items()) {
      r.metrics[name] = v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
    }
    for (const auto& [name, v] : j.at("series").items()) r.series[name] = v.get<std::vector<double>>();
    return r;
  } catch (const std::exception& e) {
    throw std::runtime_error(origin + ": not a run record: " + e.what());
  }
}

}  // namespace simloc::sim
