// Slurm job-array scripts of a sweep: DIR/slurm/array.sbatch, whose array task i runs
// `simloc sweep FILE --out DIR/shards/i --shard i/N`, and DIR/slurm/merge.sbatch, which runs
// `simloc sweep merge DIR/shards/* --out DIR` and is submitted with --dependency=afterany on the array
// (so a failed shard still gets its runs merged and reported as missing).
#pragma once

#include <filesystem>
#include <string>

namespace simloc::sim {

struct SlurmOptions {
  int array_size = 0;     // N shards (array tasks); 0: one per run, at most 1000
  std::string partition;  // --partition, empty for the default
  std::string time;       // --time, e.g. 02:00:00, empty for the partition's default
  int jobs_per_task = 1;  // --jobs of each task and its --cpus-per-task
  void ValidateOrThrow() const;  // InputError naming the option
};

struct SlurmScripts {
  std::filesystem::path array_script, merge_script;
  int array_size = 0;
};

SlurmScripts WriteSlurmScripts(const std::filesystem::path& out_dir, const std::filesystem::path& sweep_file,
                               const std::filesystem::path& simloc_binary, int total_runs, const SlurmOptions& options);

// Single-quoted for a POSIX shell.
std::string ShellQuote(const std::string& s);

}  // namespace simloc::sim

namespace simloc::sim {

struct SubmittedJobs {
  std::string array_job_id, merge_job_id;
};
// `sbatch --parsable` of the array script, then of the merge script with --dependency=afterany:ARRAY.
// Throws std::runtime_error with sbatch's output when a submission fails.
SubmittedJobs SubmitSlurmJobs(const SlurmScripts& scripts);

}  // namespace simloc::sim
