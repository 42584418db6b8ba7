#include "sim/sweep/sweep_summary.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "localizer/common/atomic_file.h"

namespace simloc::sim {
namespace {

using nlohmann::json;

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// Every setting key of any configuration, in first-seen order.
std::vector<std::string> SettingKeys(const SweepSpec& spec) {
  std::vector<std::string> keys;
  std::set<std::string> seen;
  for (const SweepConfiguration& c : spec.configurations) {
    for (const YamlOverride& o : c.settings) {
      if (seen.insert(o.key_path).second) keys.push_back(o.key_path);
    }
  }
  return keys;
}

std::vector<double> Values(const SweepSpec& spec, std::size_t config, const std::string& metric,
                           const std::map<std::string, RunRecord>& records) {
  std::vector<double> v;
  for (const auto& [key, r] : records) {
    if (r.configuration != spec.configurations[config].id) continue;
    const auto it = r.metrics.find(metric);
    if (it != r.metrics.end() && it->second) v.push_back(*it->second);
  }
  return v;
}

json SampleJson(const std::optional<SampleSummary>& s, int missing) {
  if (!s) return {{"n", 0}, {"missing", missing}};
  return {{"n", s->n},          {"missing", missing}, {"mean", s->mean}, {"std", s->std},
          {"median", s->median}, {"min", s->min},     {"max", s->max},   {"ci95", {s->ci95_lo, s->ci95_hi}}};
}

}  // namespace

int SweepSummary::exit_code() const {
  if (!missing.empty() || !broken.empty()) return 1;
  for (const BoundResult& b : bounds) {
    if (!b.ok) return 1;
  }
  return 0;
}

SweepSummary Summarize(const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                       const std::map<std::string, RunRecord>& records) {
  SweepSummary s;
  s.configurations.resize(spec.configurations.size());
  for (std::size_t c = 0; c < spec.configurations.size(); ++c) s.configurations[c].index = c;
  for (const PlannedRun& p : plan) {
    ConfigurationSummary& cs = s.configurations[p.configuration];
    ++cs.planned;
    ++s.planned;
    const auto it = records.find(p.key);
    if (it == records.end()) {
      s.missing.push_back(p.key);
      continue;
    }
    const RunRecord& r = it->second;
    ++cs.complete;
    ++s.complete;
    ++cs.outcomes[RunOutcomeName(r.outcome)];
    if (r.outcome == RunOutcome::kSuccess) ++cs.successes;
    if (r.outcome == RunOutcome::kFailed) s.failed.push_back(&r);
    if (r.outcome == RunOutcome::kCrash || r.outcome == RunOutcome::kTimeout || r.outcome == RunOutcome::kBadInput) {
      s.broken.push_back(&r);
    }
  }
  for (ConfigurationSummary& cs : s.configurations) {
    if (cs.complete > 0) cs.success = WilsonInterval(cs.successes, cs.complete);
    for (const MetricSpec& m : spec.metrics) {
      const std::vector<double> v = Values(spec, cs.index, m.name, records);
      cs.metric_missing[m.name] = cs.complete - static_cast<int>(v.size());
      cs.metrics[m.name] = v.empty() ? std::nullopt : std::optional<SampleSummary>(Summarize(v));
    }
  }
  for (const ComparisonSpec& c : spec.comparisons) {
    ComparisonResult r;
    r.spec = &c;
    const std::vector<double> a = Values(spec, c.a, c.metric, records), b = Values(spec, c.b, c.metric, records);
    r.n_a = static_cast<int>(a.size());
    r.n_b = static_cast<int>(b.size());
    if (c.welch) r.welch = WelchTTest(a, b);
    if (c.mann_whitney) r.mann_whitney = MannWhitneyU(a, b);
    s.comparisons.push_back(r);
  }
  for (const BoundSpec& b : spec.bounds) {
    for (std::size_t c = 0; c < spec.configurations.size(); ++c) {
      if (b.configuration && *b.configuration != c) continue;
      const ConfigurationSummary& cs = s.configurations[c];
      BoundResult r;
      r.spec = &b;
      r.configuration = c;
      const bool all_done = cs.complete == cs.planned && cs.planned > 0;
      if (b.min_successes) {
        r.ok = all_done && cs.successes >= *b.min_successes;
        r.measured = std::to_string(cs.successes) + " of " + std::to_string(cs.planned);
      } else if (b.min_success_rate) {
        const double rate = cs.planned > 0 ? static_cast<double>(cs.successes) / cs.planned : 0.0;
        r.ok = all_done && rate >= *b.min_success_rate;
        r.measured = Num(rate);
      } else {
        const auto& m = cs.metrics.at(b.metric);
        r.ok = all_done && m.has_value() && (!b.mean_at_most || m->mean <= *b.mean_at_most) &&
               (!b.mean_at_least || m->mean >= *b.mean_at_least);
        r.measured = m ? Num(m->mean) + " (n " + std::to_string(m->n) + ")" : "no values";
      }
      if (!all_done) r.measured += ", runs missing";
      s.bounds.push_back(r);
    }
  }
  return s;
}

void WriteResultsCsv(const std::filesystem::path& file, const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                     const std::map<std::string, RunRecord>& records) {
  const std::vector<std::string> keys = SettingKeys(spec);
  std::ostringstream out;
  out << "configuration,name,scenario";
  for (const std::string& k : keys) out << "," << CsvField(k);
  out << ",seed,outcome,exit_code,signal";
  for (const MetricSpec& m : spec.metrics) out << "," << CsvField(m.name);
  out << "\n";
  for (const PlannedRun& p : plan) {
    const auto it = records.find(p.key);
    if (it == records.end()) continue;
    const RunRecord& r = it->second;
    const SweepConfiguration& c = spec.configurations[p.configuration];
    out << c.id << "," << CsvField(c.name) << "," << CsvField(c.scenario_name);
    for (const std::string& k : keys) out << "," << CsvField(SettingValue(c, k));
    out << "," << r.seed << "," << RunOutcomeName(r.outcome) << "," << r.exit_code << "," << r.term_signal;
    for (const MetricSpec& m : spec.metrics) {
      const auto v = r.metrics.find(m.name);
      out << "," << (v != r.metrics.end() && v->second ? Num(*v->second) : "");
    }
    out << "\n";
  }
  WriteFileAtomically(file, out.str());
}

void WriteSummaryJson(const std::filesystem::path& file, const SweepSpec& spec, const SweepSummary& s,
                      const std::string& sweep_hash) {
  json j = {{"sweep", spec.name},
            {"sweep_hash_fnv1a64", sweep_hash},
            {"planned_runs", s.planned},
            {"complete_runs", s.complete},
            {"missing_runs", s.missing},
            {"configurations", json::array()},
            {"comparisons", json::array()},
            {"bounds", json::array()},
            {"failed_runs", json::array()},
            {"broken_runs", json::array()}};
  for (const ConfigurationSummary& cs : s.configurations) {
    const SweepConfiguration& c = spec.configurations[cs.index];
    json settings = json::object();
    for (const YamlOverride& o : c.settings) settings[o.key_path] = o.value_yaml;
    json cj = {{"id", c.id},
               {"name", c.name},
               {"scenario", c.scenario_name},
               {"settings", settings},
               {"planned_runs", cs.planned},
               {"complete_runs", cs.complete},
               {"outcomes", cs.outcomes},
               {"metrics", json::object()}};
    if (cs.success) {
      cj["success"] = {{"successes", cs.successes},
                       {"n", cs.complete},
                       {"rate", cs.success->rate},
                       {"wilson95", {cs.success->lo, cs.success->hi}}};
    }
    for (const MetricSpec& m : spec.metrics) cj["metrics"][m.name] = SampleJson(cs.metrics.at(m.name), cs.metric_missing.at(m.name));
    j["configurations"].push_back(cj);
  }
  for (const ComparisonResult& r : s.comparisons) {
    json cj = {{"a", spec.configurations[r.spec->a].id},
               {"b", spec.configurations[r.spec->b].id},
               {"a_name", spec.configurations[r.spec->a].name},
               {"b_name", spec.configurations[r.spec->b].name},
               {"metric", r.spec->metric},
               {"n_a", r.n_a},
               {"n_b", r.n_b}};
    if (r.welch) {
      cj["welch_t_test"] = {{"valid", r.welch->valid}, {"t", r.welch->t}, {"df", r.welch->df},
                            {"p", r.welch->p_two_sided}, {"mean_difference", r.welch->mean_difference},
                            {"cohen_d", r.welch->cohen_d}};
    }
    if (r.mann_whitney) {
      cj["mann_whitney_u"] = {{"valid", r.mann_whitney->valid}, {"u", r.mann_whitney->u}, {"z", r.mann_whitney->z},
                              {"p", r.mann_whitney->p_two_sided},
                              {"rank_biserial", r.mann_whitney->rank_biserial}};
    }
    j["comparisons"].push_back(cj);
  }
  for (const BoundResult& b : s.bounds) {
    j["bounds"].push_back({{"bound", b.spec->text},
                           {"configuration", spec.configurations[b.configuration].id},
                           {"ok", b.ok},
                           {"measured", b.measured}});
  }
  auto run_json = [](const RunRecord* r) {
    return json{{"key", r->key}, {"configuration", r->configuration}, {"seed", r->seed},
                {"outcome", RunOutcomeName(r->outcome)}, {"exit_code", r->exit_code}, {"signal", r->term_signal}};
  };
  for (const RunRecord* r : s.failed) j["failed_runs"].push_back(run_json(r));
  for (const RunRecord* r : s.broken) j["broken_runs"].push_back(run_json(r));
  WriteFileAtomically(file, j.dump(2) + "\n");
}

std::string SummaryText(const SweepSpec& spec, const SweepSummary& s) {
  std::ostringstream out;
  char buf[512];
  for (const ConfigurationSummary& cs : s.configurations) {
    const SweepConfiguration& c = spec.configurations[cs.index];
    if (cs.success) {
      std::snprintf(buf, sizeof buf, "%s %s: %d of %d runs succeeded (%.1f %%), Wilson 95 %% [%.1f %%, %.1f %%]",
                    c.id.c_str(), c.name.c_str(), cs.successes, cs.complete, 100 * cs.success->rate,
                    100 * cs.success->lo, 100 * cs.success->hi);
    } else {
      std::snprintf(buf, sizeof buf, "%s %s: no complete runs", c.id.c_str(), c.name.c_str());
    }
    out << buf;
    if (cs.complete < cs.planned) out << " (" << cs.planned - cs.complete << " runs missing)";
    out << "\n";
    for (const MetricSpec& m : spec.metrics) {
      const auto& v = cs.metrics.at(m.name);
      if (!v) continue;
      std::snprintf(buf, sizeof buf, "    %s: mean %.6g, std %.3g, median %.6g, 95 %% CI [%.6g, %.6g], n %d\n",
                    m.name.c_str(), v->mean, v->std, v->median, v->ci95_lo, v->ci95_hi, v->n);
      out << buf;
    }
  }
  for (const ComparisonResult& r : s.comparisons) {
    out << "compare " << spec.configurations[r.spec->a].id << " vs " << spec.configurations[r.spec->b].id << " on "
        << r.spec->metric << ":";
    if (r.welch && r.welch->valid) {
      std::snprintf(buf, sizeof buf, " Welch t %.4g (df %.4g) p %.4g, d %.3g;", r.welch->t, r.welch->df,
                    r.welch->p_two_sided, r.welch->cohen_d);
      out << buf;
    } else if (r.welch) {
      out << " Welch not computable;";
    }
    if (r.mann_whitney && r.mann_whitney->valid) {
      std::snprintf(buf, sizeof buf, " Mann-Whitney U %.4g p %.4g, r %.3g", r.mann_whitney->u,
                    r.mann_whitney->p_two_sided, r.mann_whitney->rank_biserial);
      out << buf;
    } else if (r.mann_whitney) {
      out << " Mann-Whitney not computable";
    }
    out << "\n";
  }
  for (const RunRecord* r : s.failed) out << "failed: " << r->key << " (an expectation did not hold)\n";
  for (const RunRecord* r : s.broken) {
    out << "BROKEN: " << r->key << " " << RunOutcomeName(r->outcome)
        << (r->term_signal ? " (signal " + std::to_string(r->term_signal) + ")" : " (exit " + std::to_string(r->exit_code) + ")")
        << "\n";
  }
  if (!s.missing.empty()) out << "MISSING: " << s.missing.size() << " planned runs have no record\n";
  for (const BoundResult& b : s.bounds) {
    out << (b.ok ? "bound ok: " : "BOUND FAILED: ") << spec.configurations[b.configuration].id << " "
        << b.spec->text << " (measured " << b.measured << ")\n";
  }
  return out.str();
}

}  // namespace simloc::sim
