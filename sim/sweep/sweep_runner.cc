#include "sim/sweep/sweep_runner.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "localizer/common/atomic_file.h"
#include "localizer/common/input_error.h"
#include "sim/sweep/process_pool.h"
#include "sim/sweep/run_record.h"
#include "sim/sweep/sweep_file.h"
#include "sim/sweep/sweep_manifest.h"
#include "sim/sweep/sweep_report.h"
#include "sim/sweep/sweep_summary.h"

namespace simloc::sim {
namespace {

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Clock(double s) {
  if (!(s >= 0) || !std::isfinite(s)) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

// Records of `plan` found in dir/records (a record that does not parse is a run that did not finish).
std::map<std::string, RunRecord> LoadRecords(const std::filesystem::path& dir, const std::vector<PlannedRun>& plan,
                                             std::ostream& err) {
  std::map<std::string, RunRecord> records;
  for (const PlannedRun& p : plan) {
    const std::filesystem::path f = dir / "records" / (p.key + ".json");
    const std::string text = ReadText(f);
    if (text.empty()) continue;
    try {
      records[p.key] = ParseRunRecord(text, f.string());
    } catch (const std::exception& e) {
      err << "warning: " << e.what() << "; the run is redone\n";
    }
  }
  return records;
}

void WriteOutputs(const std::filesystem::path& dir, const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                  const std::map<std::string, RunRecord>& records, const SweepManifest& manifest,
                  const std::string& command, bool quiet, std::ostream& out, std::ostream& err, int* exit_code) {
  const SweepSummary summary = Summarize(spec, plan, records);
  WriteResultsCsv(dir / "results.csv", spec, plan, records);
  WriteSummaryJson(dir / "summary.json", spec, summary, manifest.sweep_hash);
  WriteSweepReport(dir, spec, summary, records, {manifest.sweep_hash, manifest.binary_version, command}, &err);
  if (!quiet) {
    out << SummaryText(spec, summary) << "results: " << (dir / "results.csv").string() << ", "
        << (dir / "summary.json").string() << ", " << (dir / "report.md").string() << "\n";
  }
  *exit_code = summary.exit_code();
}

std::vector<RunRecord> ManifestRuns(const std::vector<PlannedRun>& plan, const std::map<std::string, RunRecord>& records) {
  std::vector<RunRecord> runs;
  for (const PlannedRun& p : plan) {
    const auto it = records.find(p.key);
    if (it == records.end()) continue;
    RunRecord r = it->second;
    r.metrics.clear();
    r.series.clear();
    runs.push_back(r);
  }
  return runs;
}

}  // namespace

void CheckOutputFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir.string(), 0, "--out", "exists and is not a folder");
  if (std::filesystem::exists(dir / "manifest.json")) return;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name == "slurm" || name == "shards") continue;
    throw InputError(dir.string(), 0, "--out",
                     "is not empty and holds no sweep manifest.json (not a sweep's folder): use a new folder");
  }
}

int RunSweep(const SweepRunOptions& o, std::ostream& out, std::ostream& err) {
  if (o.jobs < 1 || o.jobs > 256) throw InputError("--jobs", 0, "", "must be in [1, 256]");
  if (o.timeout_s && !(*o.timeout_s > 0)) throw InputError("--timeout", 0, "", "must be positive");
  const SweepSpec spec = LoadSweep(o.sweep_file);
  const std::vector<PlannedRun> plan = PlanRuns(spec, o.shard);
  SweepManifest manifest = MakeManifest(spec, o.sweep_file.parent_path(), o.shard, static_cast<int>(plan.size()));
  const std::filesystem::path dir = o.out_dir;
  CheckOutputFolder(dir);
  if (const std::optional<SweepManifest> existing = ReadManifest(dir)) {
    const std::string warning = CheckSameSweep(dir, *existing, manifest);
    if (!warning.empty()) err << "warning: " << warning << "\n";
    if (!existing->merged_from.empty()) {
      throw InputError((dir / "manifest.json").string(), 0, "merged_from",
                       "this folder holds a merged result; run the shards into their own folders");
    }
  }
  std::filesystem::create_directories(dir / "records");
  std::filesystem::create_directories(dir / "runs");
  WriteFileAtomically(dir / "sweep.yaml", spec.file_text);

  std::map<std::string, RunRecord> records = LoadRecords(dir, plan, err);
  std::vector<const PlannedRun*> pending;
  for (const PlannedRun& p : plan) {
    if (!records.count(p.key)) pending.push_back(&p);
  }
  manifest.runs = ManifestRuns(plan, records);
  WriteManifest(dir, manifest);

  const double timeout_s = o.timeout_s.value_or(spec.timeout_s);
  const std::string self = SelfExecutable().string();
  std::vector<ProcessJob> jobs;
  for (const PlannedRun* p : pending) {
    const SweepConfiguration& c = spec.configurations[p->configuration];
    const std::filesystem::path run_dir = dir / "runs" / p->key;
    std::filesystem::remove_all(run_dir);  // an unfinished run starts again from nothing
    std::filesystem::create_directories(run_dir);
    ProcessJob job;
    job.argv = {self, "run", c.scenario.string(), "--out", run_dir.string(), "--seed", std::to_string(p->seed), "--quiet"};
    for (const YamlOverride& s : c.settings) {
      job.argv.push_back("--set");
      job.argv.push_back(s.key_path + "=" + s.value_yaml);
    }
    job.log_file = run_dir / "simloc.log";
    jobs.push_back(job);
  }

  const bool tty = !o.quiet && isatty(STDERR_FILENO);
  const int total = static_cast<int>(plan.size()), skipped = total - static_cast<int>(pending.size());
  if (!o.quiet) {
    err << "[sweep] " << spec.name << ": " << spec.configurations.size() << " configurations x " << spec.seeds.size()
        << " seeds";
    if (!o.shard.whole()) err << ", shard " << o.shard.index << "/" << o.shard.count;
    err << ": " << total << " runs, " << skipped << " already done, " << pending.size() << " to run with --jobs "
        << o.jobs << "\n";
  }
  int done = 0, failed = 0, broken = 0;
  double wall_sum = 0;
  int running_now = 0;
  const auto start = std::chrono::steady_clock::now();
  auto progress = [&](int running, const std::string& last) {
    if (o.quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int left = static_cast<int>(pending.size()) - done;
    const double eta = done > 0 ? elapsed / done * left : NAN;
    char buf[256];
    std::snprintf(buf, sizeof buf, "[sweep] %d/%d done, %d failed, %d broken, %d running, elapsed %s, ETA %s",
                  skipped + done, total, failed, broken, running >= 0 ? running : running_now, Clock(elapsed).c_str(), Clock(eta).c_str());
    if (tty) {
      err << "\r" << buf << "   " << std::flush;
    } else if (!last.empty()) {
      err << buf << "  (" << last << ")\n";
    }
  };
  InstallStopHandlers();
  ProcessPool pool(o.jobs, timeout_s);
  const bool finished = pool.Run(
      jobs,
      [&](std::size_t i, const ProcessResult& result) {
        const PlannedRun& p = *pending[i];
        const std::filesystem::path run_dir = dir / "runs" / p.key;
        RunRecord r;
        r.key = p.key;
        r.configuration = spec.configurations[p.configuration].id;
        r.seed = p.seed;
        r.exit_code = result.exit_code;
        r.term_signal = result.term_signal;
        r.wall_s = result.wall_s;
        r.outcome = OutcomeFromStatus(result.exit_code, result.term_signal, result.timed_out);
        try {
          ExtractRunValues(ReadText(run_dir / "metrics.json"), spec, r);
        } catch (const std::exception& e) {
          err << "warning: " << p.key << ": " << e.what() << "\n";
          ExtractRunValues("", spec, r);
        }
        WriteFileAtomically(dir / "records" / (p.key + ".json"), RunRecordJson(r));
        records[p.key] = r;
        manifest.runs = ManifestRuns(plan, records);
        WriteManifest(dir, manifest);
        ++done;
        wall_sum += result.wall_s;
        if (r.outcome == RunOutcome::kFailed) ++failed;
        if (r.outcome != RunOutcome::kSuccess && r.outcome != RunOutcome::kFailed) ++broken;
        char last[160];
        std::snprintf(last, sizeof last, "%s %s, %.1f s", p.key.c_str(), RunOutcomeName(r.outcome), result.wall_s);
        progress(-1, last);
        if (r.outcome == RunOutcome::kBadInput && !o.quiet) {
          err << (tty ? "\n" : "") << "[sweep] " << p.key << " had bad input; its log (" << (run_dir / "simloc.log").string()
              << "):\n" << ReadText(run_dir / "simloc.log");
        }
      },
      [&](int running) {
        running_now = running;
        if (tty) progress(running, "");
      });
  if (tty) err << "\n";
  if (!finished) {
    err << "[sweep] stopped: " << done << " runs finished in this session were recorded; rerun the same command to "
        << "resume\n";
    return 130;
  }
  int exit_code = 0;
  WriteOutputs(dir, spec, plan, records, manifest, o.command_line, o.quiet, out, err, &exit_code);
  return exit_code;
}

int MergeSweeps(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out_dir, bool quiet,
                std::ostream& out, std::ostream& err) {
  if (dirs.empty()) throw InputError("merge", 0, "", "needs at least one shard folder");
  std::optional<SweepManifest> first;
  std::map<std::string, RunRecord> records;
  std::optional<SweepSpec> spec;
  std::vector<std::string> sources;
  for (const std::filesystem::path& d : dirs) {
    const std::optional<SweepManifest> m = ReadManifest(d);
    if (!m) throw InputError(d.string(), 0, "", "holds no sweep manifest.json (did its shard run?)");
    if (!first) {
      first = m;
      spec = LoadSweepFromString(ReadText(d / "sweep.yaml"), m->sweep_file.string(), m->base_dir);
      if (Fnv1a64Hex(spec->file_text) != m->sweep_hash) {
        throw InputError((d / "sweep.yaml").string(), 0, "", "does not match its manifest's hash");
      }
    } else if (m->sweep_hash != first->sweep_hash || m->scenario_hashes != first->scenario_hashes) {
      throw InputError((d / "manifest.json").string(), 0, "sweep.hash_fnv1a64",
                       "is a shard of another sweep than " + dirs[0].string() + " (" + m->sweep_file.string() + ")");
    } else if (m->binary_hash != first->binary_hash) {
      err << "warning: " << d.string() << " was run by another simloc binary (" << m->binary_hash << " vs "
          << first->binary_hash << ")\n";
    }
    sources.push_back(std::filesystem::absolute(d).string());
    const std::vector<PlannedRun> shard_plan = PlanRuns(*spec, m->shard);
    for (auto& [key, r] : LoadRecords(d, shard_plan, err)) {
      const auto it = records.find(key);
      if (it != records.end() && it->second.outcome != r.outcome) {
        throw InputError(d.string(), 0, key, "run " + key + " has another outcome in an earlier shard folder");
      }
      records[key] = r;
    }
  }
  const std::vector<PlannedRun> plan = PlanRuns(*spec);
  CheckOutputFolder(out_dir);
  SweepManifest manifest = *first;
  manifest.shard = {};
  manifest.planned_runs = static_cast<int>(plan.size());
  manifest.merged_from = sources;
  if (const std::optional<SweepManifest> existing = ReadManifest(out_dir)) CheckSameSweep(out_dir, *existing, manifest);
  std::filesystem::create_directories(out_dir / "records");
  WriteFileAtomically(out_dir / "sweep.yaml", spec->file_text);
  for (const auto& [key, r] : records) WriteFileAtomically(out_dir / "records" / (key + ".json"), RunRecordJson(r));
  manifest.runs = ManifestRuns(plan, records);
  WriteManifest(out_dir, manifest);
  std::string command = "simloc sweep merge";
  for (const auto& d : dirs) command += " " + d.string();
  command += " --out " + out_dir.string();
  int exit_code = 0;
  WriteOutputs(out_dir, *spec, plan, records, manifest, command, quiet, out, err, &exit_code);
  return exit_code;
}

}  // namespace simloc::sim
