#include "sim/sweep/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <set>
#include <sstream>

#include "localizer/common/atomic_file.h"

namespace simloc::sim {
namespace {

std::string Num(double v, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string Pct(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100 * v);
  return buf;
}

std::string Quote(const std::string& s) {  // for gnuplot single-quoted strings
  std::string q;
  for (char c : s) {
    if (c == '\'') q += "''";
    else q += c;
  }
  return q;
}

bool IsNumber(const std::string& s, double* out) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

std::vector<const RunRecord*> RecordsOf(const std::string& id, const std::map<std::string, RunRecord>& records) {
  std::vector<const RunRecord*> out;
  for (const auto& [k, r] : records) {
    if (r.configuration == id) out.push_back(&r);
  }
  std::sort(out.begin(), out.end(), [](const RunRecord* a, const RunRecord* b) { return a->seed < b->seed; });
  return out;
}

struct Plot {
  std::string file, title;
};

class Plotter {
 public:
  explicit Plotter(std::filesystem::path dir) : dir_(std::move(dir)) { std::filesystem::create_directories(dir_); }
  std::ostringstream& script() { return gp_; }
  void Data(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  void Begin(const std::string& png, const std::string& title, const std::string& xlabel, const std::string& ylabel) {
    gp_ << "reset\nset terminal pngcairo size 900,500 noenhanced\nset grid\nset key below\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
        << "set output '" << Quote((dir_ / png).string()) << "'\nset title '" << Quote(title) << "'\n"
        << "set xlabel '" << Quote(xlabel) << "'\nset ylabel '" << Quote(ylabel) << "'\n";
    plots_.push_back({png, title});
  }
  const std::vector<Plot>& plots() const { return plots_; }
  // Returns "" on success, else a warning.
  std::string Render() {
    if (plots_.empty()) return "";
    const std::filesystem::path script = dir_ / "report.gp";
    const std::string text_with_cd = "cd '" + Quote(dir_.string()) + "'\n" + gp_.str();
    std::ofstream(script) << text_with_cd;
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) return "gnuplot not found: plots not drawn";
    const std::string cmd = "gnuplot '" + script.string() + "' >'" + (dir_ / "gnuplot.log").string() + "' 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      std::string text = text_with_cd;
      for (std::size_t p = text.find("pngcairo"); p != std::string::npos; p = text.find("pngcairo")) text.replace(p, 8, "png");
      std::ofstream(script) << text;
      if (std::system(cmd.c_str()) != 0) return "gnuplot failed (see plots/gnuplot.log): plots not drawn";
    }
    return "";
  }

 private:
  std::filesystem::path dir_;
  std::ostringstream gp_;
  std::vector<Plot> plots_;
};

// Metric against a swept numeric key (one line per value of the other settings), or against the configuration.
void MetricPlots(Plotter& p, const SweepSpec& spec, const SweepSummary& s) {
  std::vector<std::string> numeric_keys;
  for (const std::string& key : spec.grid_keys) {
    bool all = true;
    for (const SweepConfiguration& c : spec.configurations) {
      double v = 0;
      all = all && IsNumber(SettingValue(c, key), &v);
    }
    if (all) numeric_keys.push_back(key);
  }
  for (const MetricSpec& m : spec.metrics) {
    for (const std::string& key : numeric_keys) {
      // Group configurations by everything but `key`.
      std::map<std::string, std::vector<std::size_t>> groups;
      std::vector<std::string> order;
      for (std::size_t i = 0; i < spec.configurations.size(); ++i) {
        const SweepConfiguration& c = spec.configurations[i];
        std::string label = spec.scenarios.size() > 1 ? c.scenario_name : "";
        if (!c.entry_name.empty()) label += (label.empty() ? "" : " ") + c.entry_name;
        for (const std::string& k : spec.grid_keys) {
          if (k != key) label += (label.empty() ? "" : " ") + k + "=" + SettingValue(c, k);
        }
        if (!groups.count(label)) order.push_back(label);
        groups[label].push_back(i);
      }
      const std::string png = "metric_" + m.name + "_vs_" + key + ".png";
      std::string safe = png;
      std::replace(safe.begin(), safe.end(), '/', '_');
      p.Begin(safe, m.name + " against " + key + " (mean, 95 % CI)", key, m.name);
      p.script() << "plot ";
      int g = 0;
      for (const std::string& label : order) {
        std::ostringstream d;
        for (std::size_t i : groups[label]) {
          const auto& v = s.configurations[i].metrics.at(m.name);
          if (!v) continue;
          double x = 0;
          IsNumber(SettingValue(spec.configurations[i], key), &x);
          d << Num(x, 10) << " " << Num(v->mean, 10) << " " << Num(v->ci95_lo, 10) << " " << Num(v->ci95_hi, 10) << "\n";
        }
        const std::string dat = "metric_" + m.name + "_vs_" + std::to_string(&key - &numeric_keys[0]) + "_" +
                                std::to_string(g) + ".dat";
        p.Data(dat, d.str());
        p.script() << (g ? ", " : "") << "'" << Quote(dat) << "' using 1:2:3:4 with yerrorlines title '"
                   << Quote(label.empty() ? m.name : label) << "'";
        ++g;
      }
      p.script() << "\n";
    }
    if (numeric_keys.empty()) {
      std::ostringstream d;
      for (std::size_t i = 0; i < spec.configurations.size(); ++i) {
        const auto& v = s.configurations[i].metrics.at(m.name);
        if (!v) continue;
        d << i << " " << Num(v->mean, 10) << " " << Num(v->ci95_lo, 10) << " " << Num(v->ci95_hi, 10) << " \""
          << spec.configurations[i].id << "\"\n";
      }
      const std::string dat = "metric_" + m.name + ".dat";
      p.Data(dat, d.str());
      p.Begin("metric_" + m.name + ".png", m.name + " per configuration (mean, 95 % CI)", "configuration", m.name);
      p.script() << "set xrange [-0.5:" << spec.configurations.size() - 0.5 << "]\n"
                 << "plot '" << Quote(dat) << "' using 1:2:3:4:xtic(5) with yerrorbars pointtype 7 title '" << Quote(m.name)
                 << "'\n";
    }
  }
}

void CurvePlots(Plotter& p, const SweepSpec& spec, const std::map<std::string, RunRecord>& records) {
  for (const MetricSpec& m : spec.curves) {
    p.Begin("curve_" + m.name + ".png", m.name + " per update (mean, band +-1 std over seeds)", "update", m.name);
    std::ostringstream plot;
    int n = 0;
    for (std::size_t i = 0; i < spec.configurations.size(); ++i) {
      const auto runs = RecordsOf(spec.configurations[i].id, records);
      std::size_t len = 0;
      for (const RunRecord* r : runs) len = std::max(len, r->series.count(m.name) ? r->series.at(m.name).size() : 0);
      if (len == 0) continue;
      std::ostringstream d;
      for (std::size_t k = 0; k < len; ++k) {
        double sum = 0, sq = 0;
        int count = 0;
        for (const RunRecord* r : runs) {
          const auto& v = r->series.at(m.name);
          if (k < v.size()) {
            sum += v[k];
            sq += v[k] * v[k];
            ++count;
          }
        }
        const double mean = sum / count;
        const double sd = count > 1 ? std::sqrt(std::max(0.0, (sq - count * mean * mean) / (count - 1))) : 0.0;
        d << k << " " << Num(mean, 10) << " " << Num(mean - sd, 10) << " " << Num(mean + sd, 10) << " " << count << "\n";
      }
      const std::string dat = "curve_" + m.name + "_" + spec.configurations[i].id + ".dat";
      p.Data(dat, d.str());
      const int colour = n + 1;
      plot << (n ? ", " : "") << "'" << Quote(dat) << "' using 1:3:4 with filledcurves fillcolor lt " << colour
           << " fillstyle transparent solid 0.2 notitle, '' using 1:2 with lines linecolor " << colour
           << " linewidth 2 title '" << Quote(spec.configurations[i].id + " " + spec.configurations[i].name) << "'";
      ++n;
    }
    if (n == 0) plot << "NaN notitle";
    p.script() << "plot " << plot.str() << "\n";
  }
}

void HistogramPlots(Plotter& p, const SweepSpec& spec, const std::map<std::string, RunRecord>& records) {
  for (const MetricSpec& m : spec.histograms) {
    double lo = 1e300, hi = -1e300;
    for (const auto& [k, r] : records) {
      for (double v : r.series.count(m.name) ? r.series.at(m.name) : std::vector<double>{}) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    p.Begin("histogram_" + m.name + ".png", m.name + " (all runs pooled per configuration)", m.name, "count");
    if (lo > hi) {
      p.script() << "plot NaN notitle\n";
      continue;
    }
    constexpr int kBins = 20;
    const double width = hi > lo ? (hi - lo) / kBins : 1.0;
    p.script() << "set style fill transparent solid 0.4 noborder\nset boxwidth " << Num(width, 10) << " absolute\n";
    std::ostringstream plot;
    int n = 0;
    for (std::size_t i = 0; i < spec.configurations.size(); ++i) {
      std::vector<int> counts(kBins, 0);
      int total = 0;
      for (const RunRecord* r : RecordsOf(spec.configurations[i].id, records)) {
        if (!r->series.count(m.name)) continue;
        for (double v : r->series.at(m.name)) {
          const int b = std::clamp(static_cast<int>((v - lo) / width), 0, kBins - 1);
          ++counts[b];
          ++total;
        }
      }
      if (total == 0) continue;
      std::ostringstream d;
      for (int b = 0; b < kBins; ++b) d << Num(lo + (b + 0.5) * width, 10) << " " << counts[b] << "\n";
      const std::string dat = "histogram_" + m.name + "_" + spec.configurations[i].id + ".dat";
      p.Data(dat, d.str());
      plot << (n ? ", " : "") << "'" << Quote(dat) << "' using 1:2 with boxes title '"
           << Quote(spec.configurations[i].id + " " + spec.configurations[i].name) << "'";
      ++n;
    }
    if (n == 0) plot << "NaN notitle";
    p.script() << "plot " << plot.str() << "\n";
  }
}

}  // namespace

void WriteSweepReport(const std::filesystem::path& dir, const SweepSpec& spec, const SweepSummary& s,
                      const std::map<std::string, RunRecord>& records, const ReportInfo& info, std::ostream* log) {
  Plotter plotter(dir / "plots");
  MetricPlots(plotter, spec, s);
  CurvePlots(plotter, spec, records);
  HistogramPlots(plotter, spec, records);
  const std::string warning = plotter.Render();
  if (!warning.empty() && log) *log << "warning: " << warning << "\n";

  std::ostringstream md;
  md << "# Sweep " << spec.name << "\n\n"
     << "Sweep file `" << spec.file.string() << "` (FNV-1a 64 `" << info.sweep_hash << "`), simloc "
     << info.binary_version << ". " << s.complete << " of " << s.planned << " planned runs complete; "
     << spec.seeds.size() << " seeds per configuration. Regenerate: `" << info.command << "`.\n\n";
  md << "A run succeeds when `simloc run` exits 0 (every expectation of the scenario held). Intervals: Wilson 95 % "
        "for rates, Student-t 95 % for means. p-values are two-sided: Welch's t-test, and the Mann-Whitney U test "
        "by the normal approximation with tie and continuity correction.\n\n";
  md << "## Configurations\n\n| id | configuration | runs | successes | rate (Wilson 95 %) |";
  for (const MetricSpec& m : spec.metrics) md << " " << m.name << " mean ± std [95 % CI] (n) |";
  md << "\n|---|---|---|---|---|";
  for (std::size_t i = 0; i < spec.metrics.size(); ++i) md << "---|";
  md << "\n";
  for (const ConfigurationSummary& cs : s.configurations) {
    const SweepConfiguration& c = spec.configurations[cs.index];
    md << "| " << c.id << " | " << c.name << " | " << cs.complete << "/" << cs.planned << " | " << cs.successes << " | ";
    if (cs.success) md << Pct(cs.success->rate) << " [" << Pct(cs.success->lo) << ", " << Pct(cs.success->hi) << "]";
    md << " |";
    for (const MetricSpec& m : spec.metrics) {
      const auto& v = cs.metrics.at(m.name);
      if (v) {
        md << " " << Num(v->mean) << " ± " << Num(v->std, 3) << " [" << Num(v->ci95_lo) << ", " << Num(v->ci95_hi)
           << "] (" << v->n << ") |";
      } else {
        md << " — |";
      }
    }
    md << "\n";
  }
  md << "\nMetrics (paths in each run's metrics.json):";
  for (const MetricSpec& m : spec.metrics) md << " `" << m.name << "` = `" << m.path << "`;";
  md << "\n\n## Runs that did not succeed\n\n";
  if (s.failed.empty() && s.broken.empty()) md << "None.\n";
  for (const RunRecord* r : s.failed) md << "- " << r->key << ": failed (an expectation did not hold)\n";
  for (const RunRecord* r : s.broken) {
    md << "- " << r->key << ": **" << RunOutcomeName(r->outcome) << "**"
       << (r->term_signal ? " (signal " + std::to_string(r->term_signal) + ")" : " (exit " + std::to_string(r->exit_code) + ")")
       << ", log: `runs/" << r->key << "/simloc.log`\n";
  }
  if (!s.missing.empty()) md << "\n" << s.missing.size() << " planned runs have no record (not run yet).\n";
  if (!s.comparisons.empty()) {
    md << "\n## Comparisons\n\n| a | b | metric | n | Welch t (df), p | Cohen's d | Mann-Whitney U, p | rank-biserial r |\n"
          "|---|---|---|---|---|---|---|---|\n";
    for (const ComparisonResult& r : s.comparisons) {
      md << "| " << spec.configurations[r.spec->a].id << " | " << spec.configurations[r.spec->b].id << " | "
         << r.spec->metric << " | " << r.n_a << " / " << r.n_b << " | ";
      if (r.welch && r.welch->valid) md << Num(r.welch->t) << " (" << Num(r.welch->df, 3) << "), " << Num(r.welch->p_two_sided, 3);
      else md << "—";
      md << " | " << (r.welch && r.welch->valid ? Num(r.welch->cohen_d, 3) : "—") << " | ";
      if (r.mann_whitney && r.mann_whitney->valid) md << Num(r.mann_whitney->u) << ", " << Num(r.mann_whitney->p_two_sided, 3);
      else md << "—";
      md << " | " << (r.mann_whitney && r.mann_whitney->valid ? Num(r.mann_whitney->rank_biserial, 3) : "—") << " |\n";
    }
  }
  if (!s.bounds.empty()) {
    md << "\n## Bounds\n\n";
    for (const BoundResult& b : s.bounds) {
      md << "- " << (b.ok ? "held" : "**FAILED**") << ": " << spec.configurations[b.configuration].id << " "
         << b.spec->text << " (measured " << b.measured << ")\n";
    }
  }
  if (!plotter.plots().empty()) {
    md << "\n## Plots\n\n";
    if (!warning.empty()) md << "(" << warning << "; the data and report.gp are in plots/.)\n\n";
    for (const Plot& p : plotter.plots()) md << "![" << p.title << "](plots/" << p.file << ")\n\n";
  }
  WriteFileAtomically(dir / "report.md", md.str());
}

}  // namespace simloc::sim
