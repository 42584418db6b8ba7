#include "sim/sweep/process_pool.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <thread>

namespace simloc::sim {
namespace {

volatile std::sig_atomic_t g_stop = 0;

void OnStopSignal(int) { g_stop = 1; }

struct Running {
  std::size_t job = 0;
  std::chrono::steady_clock::time_point start;
  bool timed_out = false;
};

pid_t Start(const ProcessJob& job) {
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    // Child: its own process group (so a timeout kills whatever it started), dies with the sweep.
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (std::freopen(job.log_file.c_str(), "w", stdout) != nullptr) dup2(STDOUT_FILENO, STDERR_FILENO);
    if (std::freopen("/dev/null", "r", stdin) == nullptr) _exit(127);
    execv(argv[0], argv.data());
    _exit(127);
  }
  setpgid(pid, pid);  // also from the parent, so the group exists before any kill
  return pid;
}

void KillGroup(pid_t pid, int sig) {
  if (kill(-pid, sig) != 0) kill(pid, sig);
}

}  // namespace

void InstallStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool StopRequested() { return g_stop != 0; }

ProcessPool::ProcessPool(int max_parallel, double timeout_s) : max_parallel_(max_parallel), timeout_s_(timeout_s) {
  if (max_parallel_ < 1) throw std::invalid_argument("ProcessPool: max_parallel must be >= 1");
}

bool ProcessPool::Run(const std::vector<ProcessJob>& jobs,
                      const std::function<void(std::size_t, const ProcessResult&)>& on_done,
                      const std::function<void(int)>& on_tick) {
  using Clock = std::chrono::steady_clock;
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  auto last_tick = Clock::now();
  while (next < jobs.size() || !running.empty()) {
    if (StopRequested()) {
      for (const auto& [pid, r] : running) KillGroup(pid, SIGTERM);
      const auto deadline = Clock::now() + std::chrono::seconds(3);
      while (!running.empty() && Clock::now() < deadline) {
        const pid_t pid = waitpid(-1, nullptr, WNOHANG);
        if (pid > 0) running.erase(pid);
        else std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      for (const auto& [pid, r] : running) {
        KillGroup(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
      }
      return false;
    }
    while (next < jobs.size() && static_cast<int>(running.size()) < max_parallel_) {
      const pid_t pid = Start(jobs[next]);
      running[pid] = {next, Clock::now(), false};
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      auto it = running.find(pid);
      if (it == running.end()) continue;
      ProcessResult result;
      result.timed_out = it->second.timed_out;
      result.wall_s = std::chrono::duration<double>(Clock::now() - it->second.start).count();
      if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
      if (WIFSIGNALED(status)) result.term_signal = WTERMSIG(status);
      const std::size_t job = it->second.job;
      kill(-pid, SIGKILL);  // anything the run left behind in its group
      running.erase(it);
      on_done(job, result);
      continue;
    }
    const auto now = Clock::now();
    for (auto& [p, r] : running) {
      if (!r.timed_out && std::chrono::duration<double>(now - r.start).count() > timeout_s_) {
        r.timed_out = true;
        KillGroup(p, SIGKILL);
      }
    }
    if (now - last_tick > std::chrono::milliseconds(100)) {
      last_tick = now;
      if (on_tick) on_tick(static_cast<int>(running.size()));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

std::filesystem::path SelfExecutable() { return std::filesystem::read_symlink("/proc/self/exe"); }

}  // namespace simloc::sim
