// ProcessPool: runs child processes (each `simloc run` of a sweep) at most N at once, each with its output in a
// log file, its own process group and a timeout, and reports each as it ends. A SIGINT or SIGTERM to the
// sweep stops it cleanly: nothing new starts, the running children are killed and not reported (so their runs
// do not count and are redone on resume). Children also die with the sweep if it is killed outright
// (PR_SET_PDEATHSIG). POSIX/Linux only.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace simloc::sim {

struct ProcessJob {
  std::vector<std::string> argv;  // argv[0] is the program's path
  std::filesystem::path log_file;  // stdout and stderr
};

struct ProcessResult {
  int exit_code = -1;   // -1 when ended by a signal
  int term_signal = 0;  // the signal that ended it, 0 when it exited
  bool timed_out = false;
  double wall_s = 0;
};

// Installs the SIGINT/SIGTERM handlers that set the stop flag.
void InstallStopHandlers();
bool StopRequested();

class ProcessPool {
 public:
  ProcessPool(int max_parallel, double timeout_s);
  // Runs every job; `on_done(i, result)` is called as job i ends, `on_tick(running)` about ten times a second.
  // Returns false when stopped by a signal. Throws std::runtime_error when a process cannot be started.
  bool Run(const std::vector<ProcessJob>& jobs, const std::function<void(std::size_t, const ProcessResult&)>& on_done,
           const std::function<void(int)>& on_tick);

 private:
  int max_parallel_;
  double timeout_s_;
};

// The running binary's own path (/proc/self/exe), to start `simloc run` children of the same build.
std::filesystem::path SelfExecutable();

}  // namespace simloc::sim
