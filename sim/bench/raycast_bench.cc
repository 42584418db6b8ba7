// The map ray-casting benchmark (see raycast_bench.h).
#include "sim/bench/raycast_bench.h"

#include <chrono>
#include <ctime>

#include "localizer/common/input_error.h"

namespace simloc::sim {
namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
// CPU seconds of the whole process (all threads).
double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

}  // namespace

void RaycastBenchParams::ValidateOrThrow() const {
  if (thread_counts.empty()) throw InputError("<command line>", 0, "--threads", "give at least one thread count");
  for (int t : thread_counts)
    if (t < 1) throw InputError("<command line>", 0, "--threads", "must be >= 1");
  if (!(max_range_m > 0)) throw InputError("<command line>", 0, "max_range_m", "must be positive");
  if (!(min_seconds >= 0)) throw InputError("<command line>", 0, "--min-seconds", "must not be negative");
}

RaycastBenchResult RunRaycastBench(const Map& map, const std::vector<Ray>& rays, const RaycastBenchParams& p) {
  p.ValidateOrThrow();
  const MachineLoadMeter meter;
  RaycastBenchResult result;
  for (int threads : p.thread_counts) {
    std::vector<float> ranges(rays.size());
    map.CastBatch(rays, p.max_range_m, ranges, threads);  // warm-up
    RaycastRun run;
    run.threads = threads;
    const auto t0 = Clock::now();
    const double cpu0 = ProcessCpuSeconds();
    double elapsed = 0;
    do {
      map.CastBatch(rays, p.max_range_m, ranges, threads);
      ++run.passes;
      elapsed = SecondsSince(t0);
    } while (elapsed < p.min_seconds);
    const double cpu = ProcessCpuSeconds() - cpu0;
    if (result.runs.empty()) result.ranges_m = ranges;
    else result.identical_across_threads = result.identical_across_threads && result.ranges_m == ranges;
    const double rays_cast = run.passes * double(rays.size());
    run.rays_per_s = elapsed > 0 ? rays_cast / elapsed : 0.0;
    run.rays_per_cpu_s = cpu > 0 ? rays_cast / cpu : 0.0;
    run.cpu_per_wall = elapsed > 0 ? cpu / elapsed : 0.0;
    result.runs.push_back(run);
  }
  for (float r : result.ranges_m) result.hits += r >= 0 ? 1 : 0;
  result.load = meter.Finish();
  return result;
}

}  // namespace simloc::sim
