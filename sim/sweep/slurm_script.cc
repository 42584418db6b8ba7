#include "sim/sweep/slurm_script.h"

#include <algorithm>
#include <sstream>

#include "localizer/common/atomic_file.h"
#include "localizer/common/input_error.h"

namespace simloc::sim {

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

void SlurmOptions::ValidateOrThrow() const {
  if (array_size < 0 || array_size > 100000) throw InputError("--array-size", 0, "", "must be in [1, 100000]");
  if (jobs_per_task < 1) throw InputError("--jobs", 0, "", "must be at least 1");
  for (const std::string* s : {&partition, &time}) {
    if (s->find_first_of(" \t\n'\"\\$`") != std::string::npos) {
      throw InputError(s == &partition ? "--partition" : "--time", 0, "", "must not contain spaces, quotes or '$'");
    }
  }
}

SlurmScripts WriteSlurmScripts(const std::filesystem::path& out_dir, const std::filesystem::path& sweep_file,
                               const std::filesystem::path& simloc_binary, int total_runs, const SlurmOptions& o) {
  o.ValidateOrThrow();
  const std::filesystem::path dir = std::filesystem::absolute(out_dir);
  const std::filesystem::path slurm = dir / "slurm";
  std::filesystem::create_directories(slurm);
  SlurmScripts s;
  s.array_size = o.array_size > 0 ? o.array_size : std::min(std::max(total_runs, 1), 1000);
  s.array_size = std::min(s.array_size, std::max(total_runs, 1));
  auto header = [&](std::ostringstream& out, const std::string& job, const std::string& log) {
    out << "#!/bin/bash\n"
        << "# Written by `simloc sweep --slurm`; submit with sbatch (or use --submit).\n"
        << "#SBATCH --job-name=" << job << "\n"
        << "#SBATCH --output=" << (slurm / log).string() << "\n"
        << "#SBATCH --cpus-per-task=" << o.jobs_per_task << "\n";
    if (!o.partition.empty()) out << "#SBATCH --partition=" << o.partition << "\n";
    if (!o.time.empty()) out << "#SBATCH --time=" << o.time << "\n";
  };
  std::ostringstream array;
  header(array, "simloc-sweep", "shard_%a.log");
  array << "#SBATCH --array=0-" << s.array_size - 1 << "\n"
        << "set -eu\n"
        << "i=${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}\n"
        << "exec " << ShellQuote(std::filesystem::absolute(simloc_binary).string()) << " sweep "
        << ShellQuote(std::filesystem::absolute(sweep_file).string()) << " --out "
        << ShellQuote((dir / "shards").string()) << "/\"$i\" --shard \"$i\"/" << s.array_size << " --jobs "
        << o.jobs_per_task << " --quiet\n";
  std::ostringstream merge;
  header(merge, "simloc-sweep-merge", "merge.log");
  merge << "set -eu\n"
        << "exec " << ShellQuote(std::filesystem::absolute(simloc_binary).string()) << " sweep merge";
  for (int i = 0; i < s.array_size; ++i) merge << " " << ShellQuote((dir / "shards" / std::to_string(i)).string());
  merge << " --out " << ShellQuote(dir.string()) << "\n";
  s.array_script = slurm / "array.sbatch";
  s.merge_script = slurm / "merge.sbatch";
  WriteFileAtomically(s.array_script, array.str());
  WriteFileAtomically(s.merge_script, merge.str());
  std::filesystem::permissions(s.array_script, std::filesystem::perms::owner_exec, std::filesystem::perm_options::add);
  std::filesystem::permissions(s.merge_script, std::filesystem::perms::owner_exec, std::filesystem::perm_options::add);
  return s;
}

}  // namespace simloc::sim

#include <cstdio>
#include <stdexcept>

namespace simloc::sim {
namespace {

std::string Sbatch(const std::string& args) {
  const std::string cmd = "sbatch --parsable " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot start sbatch");
  std::string output;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  const int status = pclose(pipe);
  while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
  if (status != 0 || output.empty() || output.find_first_not_of("0123456789;") != std::string::npos) {
    throw std::runtime_error("`" + cmd + "` failed: " + output);
  }
  return output.substr(0, output.find(';'));  // "ID" or "ID;cluster"
}

}  // namespace

SubmittedJobs SubmitSlurmJobs(const SlurmScripts& s) {
  SubmittedJobs j;
  j.array_job_id = Sbatch(ShellQuote(s.array_script.string()));
  j.merge_job_id = Sbatch("--dependency=afterany:" + j.array_job_id + " " + ShellQuote(s.merge_script.string()));
  return j;
}

}  // namespace simloc::sim
