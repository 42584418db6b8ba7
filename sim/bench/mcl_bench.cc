// The MCL update benchmark (see mcl_bench.h).
#include "sim/bench/mcl_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <random>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/filter/particle_filter.h"
#include "localizer/models/beam_model.h"

namespace simloc::sim {
namespace {

// A scan of `beams` beams over 180 deg cast in the map from T_world_base.
LaserScan CastScan(const Map& map, const Eigen::Isometry3d& T_world_base, const Eigen::Isometry3d& T_base_laser,
                   int beams, double max_range_m) {
  LaserScan scan;
  scan.max_range_m = max_range_m;
  scan.T_base_laser = T_base_laser;
  const Eigen::Isometry3d T_world_laser = T_world_base * T_base_laser;
  for (int i = 0; i < beams; ++i) {
    const double a = -std::numbers::pi / 2 + i * std::numbers::pi / std::max(1, beams - 1);
    scan.angles_rad.push_back(static_cast<float>(a));
    const auto r = map.Cast(T_world_laser.translation(),
                            T_world_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0), max_range_m);
    scan.ranges_m.push_back(static_cast<float>(r.value_or(max_range_m)));
    scan.max_range.push_back(r ? 0 : 1);
  }
  return scan;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  return v.size() % 2 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
}

}  // namespace

void MclBenchParams::ValidateOrThrow() const {
  if (particles.empty()) throw InputError("<command line>", 0, "--particles", "give at least one particle count");
  for (int n : particles)
    if (n <= 0) throw InputError("<command line>", 0, "--particles", "must be positive");
  if (beams <= 0) throw InputError("<command line>", 0, "--beams", "must be positive");
  if (threads <= 0) throw InputError("<command line>", 0, "--threads", "must be positive");
  if (!(max_range_m > 0)) throw InputError("<command line>", 0, "max_range_m", "must be positive");
  if (!(seconds_per_size >= 0)) throw InputError("<command line>", 0, "--seconds", "must not be negative");
  if (min_updates < 1 || max_updates < min_updates)
    throw InputError("<command line>", 0, "updates", "need 1 <= min_updates <= max_updates");
  if (poses < 1) throw InputError("<command line>", 0, "poses", "must be positive");
}

MclBenchResult RunMclBench(std::shared_ptr<const Map> map, const MclBenchParams& p,
                           const std::function<void(const MclBenchCase&)>& on_case) {
  p.ValidateOrThrow();
  const MachineLoadMeter meter;
  // Random drivable true poses (fixed seed), one scan each.
  std::mt19937_64 rng(p.seed);
  const MapBounds b = map->Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m, b.max_x_m), uy(b.min_y_m, b.max_y_m), uyaw(-3.14, 3.14);
  std::vector<Eigen::Isometry3d> truths;
  std::vector<LaserScan> scans;
  for (int tries = 0; truths.size() < static_cast<std::size_t>(p.poses) && tries < 100000; ++tries) {
    const double x = ux(rng), y = uy(rng);
    const auto g = map->GroundHeights(x, y);
    if (g.empty()) continue;
    truths.push_back(MakePose(x, y, g.front(), 0, 0, uyaw(rng)));
    scans.push_back(CastScan(*map, truths.back(), p.T_base_laser, p.beams, p.max_range_m));
  }
  if (truths.empty()) throw InputError("", 0, "map", "the map has no drivable cell to benchmark on");

  MclBenchResult result;
  result.poses = static_cast<int>(truths.size());
  for (int n : p.particles) {
    ParticleFilterParams fp;
    fp.num_particles = n;
    fp.seed = 7;
    fp.terrain.use_imu_attitude = true;
    BeamModelParams bp;
    bp.max_beams = p.beams;
    bp.threads = p.threads;
    const BeamModel model(map, bp);
    ParticleFilter filter(map, fp);
    const ImuAttitude imu{true, 0.0, 0.0};
    double total_ms = 0, predict_ms = 0, max_ms = 0, cpu_ms = 0;
    std::vector<double> wall_ms;
    int updates = 0;
    const auto bench_start = std::chrono::steady_clock::now();
    auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - bench_start).count(); };
    while (updates < p.min_updates || (elapsed_s() < p.seconds_per_size && updates < p.max_updates)) {
      const std::size_t k = static_cast<std::size_t>(updates) % truths.size();
      if (updates % 10 == 0 || k == 0) filter.InitGaussian(truths[k], 0.5, DegToRad(10), imu);
      const std::clock_t c0 = std::clock();
      const auto t0 = std::chrono::steady_clock::now();
      filter.Predict(OdometryIncrement{0.0, 0.0, 0.0}, imu);
      const auto t1 = std::chrono::steady_clock::now();
      filter.Correct(model, scans[k]);
      const auto t2 = std::chrono::steady_clock::now();
      cpu_ms += 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      const double ms = std::chrono::duration<double, std::milli>(t2 - t0).count();
      total_ms += ms;
      wall_ms.push_back(ms);
      predict_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
      max_ms = std::max(max_ms, ms);
      ++updates;
    }
    MclBenchCase c;
    c.particles = n;
    c.updates = updates;
    c.mean_ms = total_ms / updates;
    c.median_ms = Median(wall_ms);
    c.max_ms = max_ms;
    c.cpu_ms = cpu_ms / updates;
    c.predict_ms = predict_ms / updates;
    const double rays = static_cast<double>(n) * p.beams;
    c.correct_rays_per_s = rays / ((c.mean_ms - c.predict_ms) / 1000.0);
    if (!result.cases.empty()) {
      const MclBenchCase& first = result.cases.front();
      c.time_per_particle_vs_first = (c.mean_ms / first.mean_ms) / (static_cast<double>(n) / first.particles);
    }
    result.cases.push_back(c);
    if (on_case) on_case(c);
  }
  result.load = meter.Finish();
  return result;
}

}  // namespace simloc::sim
