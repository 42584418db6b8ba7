// The COAG benchmark engine (see coag_bench.h).
#include "sim/coag/coag_bench.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <ctime>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/mcl/localizer_factory.h"

namespace simloc::sim {
namespace {

double ProcessCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

void CoagBenchParams::ValidateOrThrow() const {
  if (particles.empty()) throw InputError("", 0, "particles", "give at least one sample count");
  for (int n : particles)
    if (n < 1 || n > 5'000'000) throw InputError("", 0, "particles", "must be in [1, 5000000]");
  if (sweeps < 1 || extraction_repeats < 1 || cycles < 1) throw InputError("", 0, "repeats", "must be >= 1");
  CoagTableParams p = sweep;
  p.poses = 1;
  p.ValidateOrThrow();
}

CoagBenchResult RunCoagBench(const WorldRaycaster& world, const RobotDescription& robot, const Map& ground,
                             std::shared_ptr<const Map> reference, const CoagBenchParams& params) {
  params.ValidateOrThrow();
  CoagBenchResult r;
  r.threads = params.threads > 0 ? params.threads : omp_get_max_threads();
  const int needed = std::max(params.sweeps, 2 * params.cycles);
  const auto poses = RandomTerrainPoses(world, ground, needed, params.seed);
  std::vector<StandingSweep> sweeps;
  for (int i = 0; i < needed; ++i)
    sweeps.push_back(SimulateStandingSweep(world, robot, poses[i], params.sweep, params.seed * 7919 + i));

  // Extraction: one thread, as the robot would run it beside the filter.
  std::vector<double> ms, points;
  for (int i = 0; i < params.sweeps; ++i) {
    std::size_t n = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < params.extraction_repeats; ++k) {
      const CoagSweepResult res = ClassifySweep(sweeps[i].scans, sweeps[i].context, params.sweep.coag);
      n = res.sweep.points.size();
    }
    const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ms.push_back(t / params.extraction_repeats);
    points.push_back(static_cast<double>(n));
  }
  r.extraction_ms_median = Median(ms);
  r.points_per_sweep_median = Median(points);
  r.extraction_points_per_s = r.points_per_sweep_median / (r.extraction_ms_median * 1e-3);

  // One MCL cycle: a localizer on the reference map, spread over the map, updated once by a first sweep
  // (terrain following only), then timed on the update of a second sweep after 0.2 m of odometry.
  for (int n : params.particles) {
    CoagCycleTiming timing;
    timing.particles = n;
    std::vector<double> cycle_ms, cpu_ms, beams;
    for (int c = 0; c < params.cycles; ++c) {
      LocalizerSpec spec;
      spec.algorithm = "coag";
      spec.coag = params.sweep.coag;
      spec.mcl.beam = CoagBeamModelParams();
      spec.mcl.beam.max_range_m = params.sweep.max_range_m;
      spec.mcl.beam.threads = r.threads;
      spec.mcl.filter.num_particles = n;
      spec.mcl.filter.seed = params.seed + c;
      spec.mcl.init = MclParams::InitMode::kGlobal;
      spec.mcl.update_trigger = MclParams::UpdateTrigger::kSweep;
      spec.mcl.max_scans_per_update = 1000;
      std::unique_ptr<Localizer> localizer = MakeLocalizer(spec, reference);
      double stamp = 0;
      Odometry odometry;
      auto feed = [&](const StandingSweep& sweep, int index) {
        Imu imu;
        imu.roll_rad = sweep.context.roll_rad;
        imu.pitch_rad = sweep.context.pitch_rad;
        for (LaserScan scan : sweep.scans) {
          scan.stamp_s = (stamp += 1.0 / 75.0);
          scan.sweep_index = index;
          imu.stamp_s = odometry.stamp_s = scan.stamp_s;
          localizer->OnImu(imu);
          localizer->OnOdometry(odometry);
          localizer->OnLaserScan(scan);
        }
      };
      auto trigger = [&](int index) {  // the first scan of the next half-sweep completes the current one
        LaserScan scan = sweeps[2 * c].scans.front();
        scan.stamp_s = (stamp += 1.0 / 75.0);
        scan.sweep_index = index;
        localizer->OnLaserScan(scan);
      };
      feed(sweeps[2 * c], 0);
      trigger(1);
      odometry.T_odom_base.translation().x() += 0.2;
      feed(sweeps[2 * c + 1], 1);
      const double cpu_start = ProcessCpuMs();
      trigger(2);
      cpu_ms.push_back(ProcessCpuMs() - cpu_start);
      const std::vector<UpdateDiagnostics> d = localizer->TakeDiagnostics();
      if (d.size() < 2) throw std::logic_error("bench coag: the sweeps did not trigger two updates");
      cycle_ms.push_back(d.back().wall_time_ms);
      int scored = 0;
      for (const auto& [label, count] : d.back().beams_per_class) scored += count;
      beams.push_back(scored);
    }
    timing.median_ms = Median(cycle_ms);
    timing.cpu_median_ms = Median(cpu_ms);
    timing.min_ms = *std::min_element(cycle_ms.begin(), cycle_ms.end());
    timing.max_ms = *std::max_element(cycle_ms.begin(), cycle_ms.end());
    timing.median_beams = Median(beams);
    r.cycles.push_back(timing);
  }
  return r;
}

}  // namespace simloc::sim
