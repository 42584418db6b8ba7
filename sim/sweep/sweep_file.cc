#include "sim/sweep/sweep_file.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sim/common/data_paths.h"
#include "sim/common/yaml_reader.h"

namespace simloc::sim {
namespace {

std::string Pad3(std::size_t i) {
  std::string s = std::to_string(i);
  while (s.size() < 3) s = "0" + s;
  return "c" + s;
}

std::vector<MetricSpec> ParseMetricMap(const YamlReader& parent, const std::string& section, bool series,
                                       bool allow_lists) {
  std::vector<MetricSpec> out;
  std::optional<YamlReader> r = parent.OptionalChild(section);
  if (!r) return out;
  if (!r->IsMap()) r->FailHere("expected a mapping of names to metrics.json paths");
  for (const std::string& name : r->Keys()) {
    const std::string path = r->Get<std::string>(name);
    std::string cleaned = path;
    int lists = 0;
    for (std::size_t p = cleaned.find("[]"); p != std::string::npos; p = cleaned.find("[]")) {
      ++lists;
      cleaned.erase(p, 2);
    }
    try {
      SplitYamlKeyPath(cleaned, r->file());
    } catch (const InputError& e) {
      r->Fail(name, "bad metrics.json path '" + path + "': " + e.reason());
    }
    if (lists > 1) r->Fail(name, "at most one '[]' in a path");
    if (series && lists != 1) r->Fail(name, "a curve's path marks its list with '[]', e.g. per_update[].convergence_rate");
    if (!series && !allow_lists && lists != 0) {
      r->Fail(name, "a metric is one number per run; use curves: or histograms: for '[]' paths");
    }
    for (char c : name) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) {
        r->Fail(name, "names are letters, digits, '_' and '.' (they become CSV columns and file names)");
      }
    }
    out.push_back({name, path, r->Child(name).line()});
  }
  r->Finish();
  return out;
}

// Settings from a mapping `{key.path: scalar, ...}`.
std::vector<YamlOverride> ParseSettings(const YamlReader& r) {
  std::vector<YamlOverride> out;
  if (!r.IsMap()) r.FailHere("expected a mapping of scenario key paths to values");
  for (const std::string& key : r.Keys()) {
    try {
      SplitYamlKeyPath(key, r.file());
    } catch (const InputError& e) {
      r.Fail(key, e.reason());
    }
    const YamlReader v = r.Child(key);
    if (!v.IsScalar()) r.Fail(key, "a setting's value must be a scalar");
    out.push_back({key, OverrideValueText(v.As<std::string>())});
  }
  r.Finish();
  return out;
}

bool SettingsMatch(const SweepConfiguration& c, const std::vector<YamlOverride>& wanted) {
  for (const YamlOverride& w : wanted) {
    if (w.key_path == "scenario") {
      if (c.scenario_name != w.value_yaml) return false;
    } else if (SettingValue(c, w.key_path) != w.value_yaml) {
      return false;
    }
  }
  return true;
}

std::size_t SelectConfiguration(const YamlReader& r, const std::string& key, const std::vector<SweepConfiguration>& cs) {
  const YamlReader sel = r.Child(key);
  std::vector<std::size_t> hits;
  std::string what;
  if (sel.IsScalar()) {
    what = sel.As<std::string>();
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (cs[i].name == what || cs[i].entry_name == what || cs[i].id == what) hits.push_back(i);
    }
  } else if (sel.IsMap()) {
    const std::vector<YamlOverride> wanted = ParseSettings(sel);
    for (const YamlOverride& w : wanted) what += (what.empty() ? "" : ", ") + w.key_path + "=" + w.value_yaml;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (SettingsMatch(cs[i], wanted)) hits.push_back(i);
    }
  } else {
    r.Fail(key, "expected a configuration's name or a mapping of key paths to values that picks one");
  }
  if (hits.size() != 1) {
    r.Fail(key, "'" + what + "' matches " + std::to_string(hits.size()) + " configurations (must be exactly one)");
  }
  return hits[0];
}

}  // namespace

std::string OverrideValueText(const std::string& scalar) { return YamlScalarText(scalar); }

std::string SettingValue(const SweepConfiguration& c, const std::string& key_path) {
  std::string v;
  for (const YamlOverride& o : c.settings) {
    if (o.key_path == key_path) v = o.value_yaml;  // the last one wins, as when applied
  }
  return v;
}

std::vector<uint64_t> ParseSeedList(const std::string& text, const std::string& file, int line, const std::string& key) {
  std::vector<uint64_t> seeds;
  std::stringstream ss(text);
  std::string part;
  auto bad = [&](const std::string& why) { throw InputError(file, line, key, why); };
  auto number = [&](const std::string& s) -> uint64_t {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19) {
      bad("'" + text + "': expected seeds like 1-10 or 1-3,7 (non-negative integers)");
    }
    return std::stoull(s);
  };
  while (std::getline(ss, part, ',')) {
    part.erase(0, part.find_first_not_of(' '));
    part.erase(part.find_last_not_of(' ') + 1);
    const std::size_t dash = part.find('-');
    if (dash == std::string::npos) {
      seeds.push_back(number(part));
    } else {
      const uint64_t from = number(part.substr(0, dash)), to = number(part.substr(dash + 1));
      if (from > to) bad("empty seed range '" + part + "'");
      if (to - from > 1000000) bad("seed range '" + part + "' is over a million seeds");
      for (uint64_t s = from; s <= to; ++s) seeds.push_back(s);
    }
  }
  if (seeds.empty()) bad("no seeds");
  std::set<uint64_t> seen;
  for (uint64_t s : seeds) {
    if (!seen.insert(s).second) bad("seed " + std::to_string(s) + " is listed twice");
  }
  return seeds;
}

SweepSpec LoadSweepFromString(const std::string& text, const std::string& name, const std::filesystem::path& base_dir) {
  const YamlReader r = YamlReader::LoadString(text, name);
  SweepSpec s;
  s.file = name;
  s.file_text = text;
  s.name = r.Get<std::string>("name", std::filesystem::path(name).stem().string());

  // Scenarios: a bare name is scenarios/NAME.yaml; a path is taken relative to the sweep file.
  const YamlReader scen = r.Child("scenarios");
  std::vector<std::string> scenario_values;
  if (scen.IsScalar()) {
    scenario_values.push_back(scen.As<std::string>());
  } else {
    for (const YamlReader& item : scen.Items()) scenario_values.push_back(item.As<std::string>());
  }
  if (scenario_values.empty()) r.Fail("scenarios", "needs at least one scenario");
  for (const std::string& v : scenario_values) {
    std::filesystem::path p = ResolveDataFile(v, "scenarios", base_dir);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) r.Fail("scenarios", "scenario '" + v + "' not found (" + p.string() + ")");
    s.scenarios.push_back(std::filesystem::weakly_canonical(p));
  }

  // Configuration entries (each with a name and `set:`), default one empty entry.
  struct Entry {
    std::string name;
    std::vector<YamlOverride> set;
  };
  std::vector<Entry> entries;
  if (std::optional<YamlReader> list = r.OptionalChild("configurations")) {
    std::set<std::string> names;
    for (const YamlReader& item : list->Items()) {
      Entry e;
      e.name = item.Get<std::string>("name");
      if (!names.insert(e.name).second) item.Fail("name", "configuration name '" + e.name + "' is used twice");
      if (std::optional<YamlReader> set = item.OptionalChild("set")) e.set = ParseSettings(*set);
      item.Finish();
      entries.push_back(e);
    }
    if (entries.empty()) list->FailHere("needs at least one entry");
  } else {
    entries.push_back({});
  }

  // Grid: every combination, the first key varying slowest.
  std::vector<std::vector<std::string>> grid_values;
  if (std::optional<YamlReader> grid = r.OptionalChild("grid")) {
    if (!grid->IsMap()) grid->FailHere("expected a mapping of scenario key paths to lists of values");
    for (const std::string& key : grid->Keys()) {
      try {
        SplitYamlKeyPath(key, r.file());
      } catch (const InputError& e) {
        grid->Fail(key, e.reason());
      }
      const YamlReader values = grid->Child(key);
      if (!values.IsSequence()) grid->Fail(key, "expected a list of values, e.g. [1000, 10000]");
      std::vector<std::string> vs;
      for (const YamlReader& v : values.Items()) {
        if (!v.IsScalar()) grid->Fail(key, "grid values must be scalars");
        vs.push_back(OverrideValueText(v.As<std::string>()));
      }
      if (vs.empty()) grid->Fail(key, "empty list of values");
      if (std::set<std::string>(vs.begin(), vs.end()).size() != vs.size()) grid->Fail(key, "a value is listed twice");
      s.grid_keys.push_back(key);
      grid_values.push_back(vs);
    }
    grid->Finish();
  }
  std::vector<std::vector<YamlOverride>> combos = {{}};
  for (std::size_t k = 0; k < s.grid_keys.size(); ++k) {
    std::vector<std::vector<YamlOverride>> next;
    for (const auto& c : combos) {
      for (const std::string& v : grid_values[k]) {
        auto n = c;
        n.push_back({s.grid_keys[k], v});
        next.push_back(n);
      }
    }
    combos = next;
  }
  for (const std::filesystem::path& scenario : s.scenarios) {
    for (const Entry& e : entries) {
      for (const auto& combo : combos) {
        SweepConfiguration c;
        c.id = Pad3(s.configurations.size());
        c.scenario = scenario;
        c.scenario_name = scenario.stem().string();
        c.entry_name = e.name;
        c.settings = e.set;
        c.settings.insert(c.settings.end(), combo.begin(), combo.end());
        std::string label = s.scenarios.size() > 1 ? c.scenario_name : "";
        if (!e.name.empty()) label += (label.empty() ? "" : " ") + e.name;
        for (const YamlOverride& o : combo) label += (label.empty() ? "" : " ") + o.key_path + "=" + o.value_yaml;
        c.name = label.empty() ? c.scenario_name : label;
        s.configurations.push_back(c);
      }
    }
  }
  if (s.configurations.size() > 10000) r.Fail("grid", "over 10000 configurations");

  const YamlReader seeds = r.Child("seeds");
  if (seeds.IsSequence()) {
    std::string joined;
    for (const YamlReader& v : seeds.Items()) joined += (joined.empty() ? "" : ",") + v.As<std::string>();
    s.seeds = ParseSeedList(joined, r.file(), seeds.line(), "seeds");
  } else {
    s.seeds = ParseSeedList(seeds.As<std::string>(), r.file(), seeds.line(), "seeds");
  }
  s.timeout_s = r.Get<double>("timeout_s", s.timeout_s);
  if (!(s.timeout_s > 0 && s.timeout_s <= 1e6)) r.Fail("timeout_s", "must be in (0, 1e6] s");

  s.metrics = ParseMetricMap(r, "metrics", false, false);
  s.curves = ParseMetricMap(r, "curves", true, true);
  s.histograms = ParseMetricMap(r, "histograms", false, true);
  std::set<std::string> all_names;
  for (const auto* list : {&s.metrics, &s.curves, &s.histograms}) {
    for (const MetricSpec& m : *list) {
      if (!all_names.insert(m.name).second) {
        throw InputError(r.file(), m.line, m.name, "the name is used twice across metrics, curves and histograms");
      }
    }
  }

  if (std::optional<YamlReader> comps = r.OptionalChild("comparisons")) {
    for (const YamlReader& item : comps->Items()) {
      ComparisonSpec c;
      c.line = item.line();
      c.a = SelectConfiguration(item, "a", s.configurations);
      c.b = SelectConfiguration(item, "b", s.configurations);
      if (c.a == c.b) item.Fail("b", "compares a configuration with itself");
      c.metric = item.Get<std::string>("metric");
      if (std::none_of(s.metrics.begin(), s.metrics.end(), [&](const MetricSpec& m) { return m.name == c.metric; })) {
        item.Fail("metric", "'" + c.metric + "' is not a name under metrics:");
      }
      if (std::optional<YamlReader> tests = item.OptionalChild("tests")) {
        c.welch = c.mann_whitney = false;
        for (const YamlReader& t : tests->Items()) {
          const std::string v = t.As<std::string>();
          if (v == "welch") c.welch = true;
          else if (v == "mann_whitney") c.mann_whitney = true;
          else t.FailHere("unknown test '" + v + "' (expected welch or mann_whitney)");
        }
        if (!c.welch && !c.mann_whitney) tests->FailHere("needs at least one test");
      }
      item.Finish();
      s.comparisons.push_back(c);
    }
  }

  if (std::optional<YamlReader> expect = r.OptionalChild("expect")) {
    for (const YamlReader& item : expect->Items()) {
      BoundSpec b;
      b.line = item.line();
      if (item.Has("configuration")) b.configuration = SelectConfiguration(item, "configuration", s.configurations);
      if (item.Has("min_successes")) {
        b.min_successes = item.Get<int>("min_successes");
        if (*b.min_successes < 0 || *b.min_successes > static_cast<int>(s.seeds.size())) {
          item.Fail("min_successes", "must be in [0, " + std::to_string(s.seeds.size()) + "] (the seed count)");
        }
        b.text = "at least " + std::to_string(*b.min_successes) + " of " + std::to_string(s.seeds.size()) +
                 " seeds succeed";
      }
      if (item.Has("min_success_rate")) {
        b.min_success_rate = item.GetInRange("min_success_rate", 0.0, 1.0, 0.0);
        b.text = "success rate at least " + item.Get<std::string>("min_success_rate");
      }
      if (item.Has("metric")) {
        b.metric = item.Get<std::string>("metric");
        if (std::none_of(s.metrics.begin(), s.metrics.end(), [&](const MetricSpec& m) { return m.name == b.metric; })) {
          item.Fail("metric", "'" + b.metric + "' is not a name under metrics:");
        }
        b.mean_at_most = item.Optional<double>("mean_at_most");
        b.mean_at_least = item.Optional<double>("mean_at_least");
        if (!b.mean_at_most && !b.mean_at_least) item.Fail("metric", "needs mean_at_most or mean_at_least");
        b.text = "mean " + b.metric + (b.mean_at_most ? " <= " + item.Get<std::string>("mean_at_most") : "") +
                 (b.mean_at_least ? " >= " + item.Get<std::string>("mean_at_least") : "");
      }
      const int kinds = (b.min_successes ? 1 : 0) + (b.min_success_rate ? 1 : 0) + (b.metric.empty() ? 0 : 1);
      if (kinds != 1) item.FailHere("a bound is exactly one of min_successes, min_success_rate or metric");
      item.Finish();
      s.bounds.push_back(b);
    }
  }
  r.Finish();
  return s;
}

SweepSpec LoadSweep(const std::filesystem::path& file, std::optional<std::filesystem::path> base_dir) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return LoadSweepFromString(ss.str(), file.string(), base_dir ? *base_dir : file.parent_path());
}

}  // namespace simloc::sim
