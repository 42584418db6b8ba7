// simloc bench mcl: milliseconds per MCL update (motion + 181-beam beam-model weighting + resampling +
// clustered estimate) on the campus MLS map at 0.1 m (loaded, or built once into the map cache), for 1,000
// particles and the scaling to 100,000 and 500,000. The particle cloud is Gaussian (0.5 m, 10 deg) around
// random drivable poses and the scan is cast in the same map from the true pose, so the work matches tracking.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <vector>

#include "localizer/models/beam_model.h"
#include "localizer/common/input_error.h"
#include "localizer/map/map_io.h"
#include "localizer/filter/particle_filter.h"
#include "localizer/common/pose.h"
#include "sim/cli/commands.h"
#include "sim/common/data_paths.h"
#include "sim/scenario/localizer_config.h"
#include "sim/evaluation/localizer_map.h"
#include "sim/scenario/scenario.h"
#include "sim/world/world_loader.h"

namespace simloc::cli {
namespace {

struct BenchMclOptions {
  std::string map_file;
  std::string world = "campus";
  double cell_m = 0.1;
  std::vector<int> particles = {1000, 100000, 500000};
  int beams = 181;
  int threads = 0;
  double seconds_per_size = 2.0;
  bool json = false;
};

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
    const auto r = map.Cast(T_world_laser.translation(), T_world_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0),
                            max_range_m);
    scan.ranges_m.push_back(static_cast<float>(r.value_or(max_range_m)));
    scan.max_range.push_back(r ? 0 : 1);
  }
  return scan;
}

void BenchMcl(const BenchMclOptions& o) {
  std::shared_ptr<const Map> map;
  std::string map_name;
  const auto load_start = std::chrono::steady_clock::now();
  if (!o.map_file.empty()) {
    map = std::shared_ptr<const Map>(LoadMap(o.map_file));
    map_name = o.map_file;
  } else {
    sim::Scenario s;
    s.world_file = sim::ResolveDataFile(o.world, "worlds", std::filesystem::current_path());
    s.world = sim::LoadWorld(s.world_file);
    s.source = s.world_file;
    sim::MapSpec spec;
    spec.kind = "mls";
    spec.source = "geometry";
    spec.cell_m = o.cell_m;
    spec.cache_dir = sim::DefaultMapCacheDir();
    map = sim::LoadLocalizerMap(spec, s, o.json ? nullptr : &std::cerr);
    map_name = s.world.name + " mls geometry " + std::to_string(o.cell_m) + " m";
  }
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
  const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();

  // Random drivable true poses (fixed seed), one scan each; every update uses the next pose.
  std::mt19937_64 rng(20240601);
  const MapBounds b = map->Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m, b.max_x_m), uy(b.min_y_m, b.max_y_m), uyaw(-3.14, 3.14);
  const Eigen::Isometry3d T_base_laser = MakePose(0.17, 0, 0.49, 0, 0, 0);
  std::vector<Eigen::Isometry3d> truths;
  std::vector<LaserScan> scans;
  for (int tries = 0; truths.size() < 16 && tries < 100000; ++tries) {
    const double x = ux(rng), y = uy(rng);
    const auto g = map->GroundHeights(x, y);
    if (g.empty()) continue;
    truths.push_back(MakePose(x, y, g.front(), 0, 0, uyaw(rng)));
    scans.push_back(CastScan(*map, truths.back(), T_base_laser, o.beams, 40.0));
  }
  if (truths.empty()) throw InputError(map_name, 0, "", "the map has no drivable cell to benchmark on");

  nlohmann::json results = nlohmann::json::array();
  double first_ms = 0.0;  // the first particle count's time, for the scaling figures
  int first_n = 0;
  if (!o.json)
    std::printf("bench mcl: %s (loaded/built in %.2f s), %d beams per scan, %d threads\n", map_name.c_str(), load_s,
                o.beams, threads);
  for (int n : o.particles) {
    if (n <= 0) throw InputError("--particles", 0, "", "must be positive");
    ParticleFilterParams fp;
    fp.num_particles = n;
    fp.seed = 7;
    fp.terrain.use_imu_attitude = true;
    BeamModelParams bp;
    bp.max_beams = o.beams;
    bp.threads = threads;
    const BeamModel model(map, bp);
    ParticleFilter filter(map, fp);
    ImuAttitude imu{true, 0.0, 0.0};
    double total_ms = 0, predict_ms = 0, max_ms = 0, cpu_ms = 0;
    std::vector<double> wall_ms;
    int updates = 0;
    const auto bench_start = std::chrono::steady_clock::now();
    while (updates < 3 || (std::chrono::duration<double>(std::chrono::steady_clock::now() - bench_start).count() <
                               o.seconds_per_size && updates < 200)) {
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
    const double mean_ms = total_ms / updates;
    // The median: a shared machine's stalls make the mean drift, not the typical update.
    std::sort(wall_ms.begin(), wall_ms.end());
    const std::size_t mid = wall_ms.size() / 2;
    const double median_ms = wall_ms.size() % 2 ? wall_ms[mid] : 0.5 * (wall_ms[mid - 1] + wall_ms[mid]);
    if (first_n == 0) first_n = n, first_ms = mean_ms;
    // 1.0: the time grows exactly in proportion to the particles.
    const double scaling = (mean_ms / first_ms) / (static_cast<double>(n) / first_n);
    const double rays = static_cast<double>(n) * o.beams;
    const double rays_per_s = rays / ((mean_ms - predict_ms / updates) / 1000.0);
    if (o.json) {
      results.push_back({{"particles", n}, {"beams", o.beams}, {"updates", updates},
                         {"median_ms_per_update", median_ms}, {"ms_per_update", mean_ms},
                         {"max_ms_per_update", max_ms}, {"cpu_ms_per_update", cpu_ms / updates},
                         {"idle_machine_estimate_ms", cpu_ms / updates / threads}, {"predict_ms", predict_ms / updates},
                         {"correct_rays_per_s", rays_per_s},
                         {"time_per_particle_vs_first", scaling}});
    } else {
      // CPU time / threads is what the update would take with the cores to itself (the machine is shared).
      const double idle_ms = cpu_ms / updates / threads;
      std::printf("  %7d particles x %d beams: median %9.2f ms/update wall (mean %.2f, max %.2f, motion+terrain "
                  "%.2f), %9.2f ms CPU (%.2f ms on %d idle cores), %6.2f M rays/s in the correction, time per "
                  "particle x%.2f of the first, %d updates%s\n",
                  n, o.beams, median_ms, mean_ms, max_ms, predict_ms / updates, cpu_ms / updates, idle_ms, threads,
                  rays_per_s / 1e6, scaling, updates,
                  n == 1000 ? (median_ms <= 15.0 ? "  [target <= 15 ms (median): met]" : "  [target <= 15 ms (median): MISSED]")
                            : "");
      std::fflush(stdout);
    }
  }
  if (o.json) {
    nlohmann::json j = {{"map", map_name}, {"map_load_or_build_s", load_s}, {"threads", threads},
                        {"beams", o.beams}, {"results", results}};
    std::cout << j.dump(2) << "\n";
  }
}

}  // namespace

void RegisterMclCommands(CLI::App& /*app*/, CLI::App& bench, CliContext& /*ctx*/) {
  auto opts = std::make_shared<BenchMclOptions>();
  CLI::App* cmd = bench.add_subcommand("mcl", "ms per MCL update on the campus MLS map (1,000 to 500,000 particles)");
  cmd->add_option("--map", opts->map_file, "map file (default: campus MLS from geometry, built once into the cache)");
  cmd->add_option("--world", opts->world, "world to build the map of when --map is not given")->capture_default_str();
  cmd->add_option("--cell", opts->cell_m, "cell size of the built map [m]")->capture_default_str();
  cmd->add_option("--particles", opts->particles, "particle counts to time")->capture_default_str();
  cmd->add_option("--beams", opts->beams, "beams per scan")->capture_default_str();
  cmd->add_option("--threads", opts->threads, "threads (0: all)")->capture_default_str();
  cmd->add_option("--seconds", opts->seconds_per_size, "time budget per particle count [s]")->capture_default_str();
  cmd->add_flag("--json", opts->json, "machine-readable output");
  cmd->callback([opts] {
    if (opts->beams <= 0) throw InputError("--beams", 0, "", "must be positive");
    if (!(opts->cell_m > 0)) throw InputError("--cell", 0, "", "must be positive");
    BenchMcl(*opts);
  });
}

}  // namespace simloc::cli
