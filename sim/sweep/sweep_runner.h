// Running a sweep: RunSweep runs every planned (configuration, seed) of one shard as its own `simloc run`
// process (at most `jobs` at once) into DIR/runs/KEY/, records each as it ends (DIR/records/KEY.json,
// atomically), keeps DIR/manifest.json current, skips runs already recorded and redoes unfinished ones, then
// writes results.csv, summary.json and report.md. MergeSweeps combines shard folders into one result.
// Both return the exit code: 0 all runs complete, none broken, every bound held; 1 otherwise; InputError (2)
// for bad input, such as a DIR that holds another sweep; 130 when stopped by SIGINT/SIGTERM.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "sim/sweep/sweep_plan.h"

namespace simloc::sim {

struct SweepRunOptions {
  std::filesystem::path sweep_file;
  std::filesystem::path out_dir;
  int jobs = 1;
  Shard shard;
  std::optional<double> timeout_s;  // over the file's timeout_s
  bool quiet = false;               // no progress, no summary
  std::string command_line;         // for the report
};

int RunSweep(const SweepRunOptions& options, std::ostream& out, std::ostream& err);

int MergeSweeps(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out_dir, bool quiet,
                std::ostream& out, std::ostream& err);

// Throws InputError when `dir` exists, is not empty, and holds no sweep manifest (only --slurm's slurm/ and
// shards/ folders are allowed there).
void CheckOutputFolder(const std::filesystem::path& dir);

}  // namespace simloc::sim
