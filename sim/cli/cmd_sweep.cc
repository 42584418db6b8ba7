// simloc sweep FILE --out DIR: many seeds and configurations of scenarios, each run its own `simloc run`
// process, with statistics and a report (sim/sweep/); --shard and --slurm for clusters; simloc sweep merge.
// Format and outputs: docs/sweeps.md.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "localizer/common/input_error.h"
#include "sim/cli/commands.h"
#include "sim/sweep/process_pool.h"
#include "sim/sweep/slurm_script.h"
#include "sim/sweep/sweep_file.h"
#include "sim/sweep/sweep_plan.h"
#include "sim/sweep/sweep_runner.h"

namespace simloc::cli {
namespace {

struct SweepOptions {
  std::string file, out, shard;
  int jobs = 1;
  std::optional<double> timeout_s;
  bool quiet = false;
  bool force = false;  // --force: clear a used --out folder first instead of resuming or refusing it
  bool slurm = false, submit = false;
  int array_size = 0;
  std::string partition, time;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
};

std::string CommandLine(const SweepOptions& o) {
  std::string c = "simloc sweep " + o.file + " --out " + o.out;
  if (o.jobs != 1) c += " --jobs " + std::to_string(o.jobs);
  if (!o.shard.empty()) c += " --shard " + o.shard;
  return c;
}

// --force: empties DIR (a used folder of anything, another sweep's, or an earlier run of this one), so the sweep
// starts from nothing, as `simloc run --force` does.
void ClearFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir.string(), 0, "--out", "exists and is not a folder");
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::filesystem::remove_all(entry.path(), ec);
    if (ec) throw InputError(dir.string(), 0, "--out", "cannot clear '" + entry.path().string() + "': " + ec.message());
  }
  if (ec) throw InputError(dir.string(), 0, "--out", "cannot list the folder: " + ec.message());
}

void SweepCommand(const SweepOptions& o, CliContext& ctx) {
  if (o.file.empty()) throw InputError("sweep", 0, "", "needs a sweep FILE (or `merge DIR...`); see --help");
  if (o.out.empty()) throw InputError("sweep", 0, "--out", "--out DIR is required");
  if (o.submit && !o.slurm) throw InputError("--submit", 0, "", "only with --slurm");
  if (o.force) ClearFolder(o.out);
  if (o.slurm) {
    if (!o.shard.empty()) throw InputError("--shard", 0, "", "not with --slurm (each array task is a shard)");
    const sim::SweepSpec spec = sim::LoadSweep(o.file);
    sim::CheckOutputFolder(o.out);
    sim::SlurmOptions so;
    so.array_size = o.array_size;
    so.partition = o.partition;
    so.time = o.time;
    so.jobs_per_task = o.jobs;
    const int total = static_cast<int>(sim::PlanRuns(spec).size());
    const sim::SlurmScripts s = sim::WriteSlurmScripts(o.out, o.file, sim::SelfExecutable(), total, so);
    std::cout << "wrote " << s.array_script.string() << " (" << s.array_size << " array tasks over " << total
              << " runs) and " << s.merge_script.string() << "\n";
    if (!o.submit) {
      std::cout << "submit: jid=$(sbatch --parsable " << s.array_script.string()
                << ") && sbatch --dependency=afterany:$jid " << s.merge_script.string() << "\n";
      return;
    }
    const sim::SubmittedJobs j = sim::SubmitSlurmJobs(s);
    std::cout << "submitted array job " << j.array_job_id << " and merge job " << j.merge_job_id
              << " (after the array); the merged results go to " << o.out << "\n";
    return;
  }
  sim::SweepRunOptions r;
  r.sweep_file = o.file;
  r.out_dir = o.out;
  r.jobs = o.jobs;
  if (!o.shard.empty()) r.shard = sim::ParseShard(o.shard);
  r.timeout_s = o.timeout_s;
  r.quiet = o.quiet;
  r.command_line = CommandLine(o);
  ctx.exit_code = sim::RunSweep(r, std::cout, std::cerr);
}

}  // namespace

void RegisterSweepCommands(CLI::App& app, CLI::App& /*bench*/, CliContext& ctx) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run every (configuration, seed) of a sweep file as its own `simloc run`, in parallel; resumable; writes "
      "results.csv, summary.json (statistics, tests) and report.md with plots (docs/sweeps.md)");
  cmd->add_option("file", o->file, "Sweep YAML file (scenarios/sweeps/*.yaml)");
  cmd->add_option("--out", o->out,
                  "Output folder; rerunning into it resumes (a used folder that is not this sweep's is refused)");
  cmd->add_flag("--force", o->force, "Clear the --out folder first: start again instead of resuming or refusing");
  cmd->add_option("--jobs", o->jobs, "Runs at once (default 1)")->check(CLI::Range(1, 256));
  cmd->add_option("--shard", o->shard, "Run only shard I of N (I/N, 0 <= I < N; run k belongs to shard k mod N)");
  cmd->add_option("--timeout", o->timeout_s, "Per-run timeout [s] over the file's timeout_s");
  cmd->add_flag("--quiet", o->quiet, "No progress or summary output");
  cmd->add_flag("--slurm", o->slurm, "Write a Slurm job-array script (task i runs shard i) and a dependent merge job");
  cmd->add_option("--array-size", o->array_size, "With --slurm: array tasks (shards); default one per run, at most 1000");
  cmd->add_option("--partition", o->partition, "With --slurm: sbatch --partition");
  cmd->add_option("--time", o->time, "With --slurm: sbatch --time per task (e.g. 02:00:00)");
  cmd->add_flag("--submit", o->submit, "With --slurm: submit both jobs with sbatch");
  cmd->footer(
      "Exit: 0 every run complete and none crashed or timed out, every bound under expect: held; 1 otherwise; "
      "2 bad input (the sweep file, or DIR holding another sweep); 130 stopped by a signal (rerun to resume).");

  CLI::App* merge = cmd->add_subcommand("merge", "Combine shard folders of one sweep into one result");
  merge->add_option("dirs", o->merge_dirs, "Shard folders (each ran `simloc sweep ... --shard I/N`)")->required();
  merge->add_option("--out", o->merge_out, "Output folder of the merged result")->required();
  merge->add_flag("--quiet", o->quiet, "No summary output");
  merge->callback([o, &ctx] {
    std::vector<std::filesystem::path> dirs(o->merge_dirs.begin(), o->merge_dirs.end());
    ctx.exit_code = sim::MergeSweeps(dirs, o->merge_out, o->quiet, std::cout, std::cerr);
  });
  cmd->callback([o, merge, &ctx] {
    if (merge->parsed()) return;
    SweepCommand(*o, ctx);
  });
}

}  // namespace simloc::cli
