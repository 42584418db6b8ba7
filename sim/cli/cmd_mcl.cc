// simloc bench mcl: milliseconds per MCL update (sim/bench/mcl_bench.h), wall clock and CPU, on the campus MLS
// map at 0.1 m (loaded, or built once into the map cache): a 1,000-particle tracking cloud and 100,000- and
// 500,000-particle global clouds, each weighed against its own scan, with the laser mounted as the robot file says. This file parses the options, loads the map and the robot, runs
// the engine and prints.
#include <omp.h>

#include <chrono>
#include <algorithm>
#include <cstdio>
#include <string>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "localizer/common/input_error.h"
#include "localizer/map/map_io.h"
#include "sim/bench/mcl_bench.h"
#include "sim/cli/bench_report.h"
#include "sim/cli/commands.h"
#include "sim/common/data_paths.h"
#include "sim/evaluation/localizer_map.h"
#include "sim/robot/robot_loader.h"
#include "sim/scenario/localizer_config.h"
#include "sim/scenario/scenario.h"
#include "sim/sensors/pan_tilt_unit.h"
#include "sim/world/world_loader.h"

namespace simloc::cli {
namespace {

struct BenchMclOptions {
  std::string map_file;
  std::string world = "campus";
  std::string robot = "pioneer2at";
  double cell_m = 0.1;
  std::vector<int> particles = {1000};
  std::vector<int> global_particles = {100000, 500000};
  int beams = 181;
  int scan_beams = 181;
  int global_beams = 40;
  double tracking_sigma_m = 0.1;
  double tracking_sigma_yaw_deg = 1.5;
  std::vector<double> global_region = {-60, -40, 60, 40};
  std::vector<std::string> global_models = {"beam", "likelihood_field"};
  std::vector<std::string> models = {"beam"};  // of the tracking clouds
  int threads = 0;
  double seconds_per_size = 2.0;
  bool json = false;
};

void BenchMcl(const BenchMclOptions& o) {
  const std::filesystem::path cwd = std::filesystem::current_path();
  const sim::RobotDescription robot = sim::LoadRobot(sim::ResolveDataFile(o.robot, "robots", cwd));
  sim::MclBenchParams params;
  params.particles = o.particles;
  params.global_particles = o.global_particles;
  if (params.global_particles == std::vector<int>{0}) params.global_particles.clear();
  params.beams = o.beams;
  params.scan_beams = o.scan_beams;
  params.global_model.max_beams = o.global_beams;
  params.field_model.max_beams = o.global_beams;
  params.global_models = o.global_models;
  params.tracking_models = o.models;
  params.tracking_sigma_xy_m = o.tracking_sigma_m;
  params.tracking_sigma_yaw_rad = o.tracking_sigma_yaw_deg * 3.14159265358979323846 / 180.0;
  if (o.global_region.size() != 4) throw InputError("<command line>", 0, "--global-region", "give min_x min_y max_x max_y");
  params.global_region = {o.global_region[0], o.global_region[1], o.global_region[2], o.global_region[3]};
  params.threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  params.seconds_per_size = o.seconds_per_size;
  params.T_base_laser = sim::LaserPoseInBase(robot.pan_tilt, 0.0, 0.0);
  params.ValidateOrThrow();  // before a map build of minutes

  std::shared_ptr<const Map> map;
  std::string map_name;
  const auto load_start = std::chrono::steady_clock::now();
  if (!o.map_file.empty()) {
    map = std::shared_ptr<const Map>(LoadMap(o.map_file));
    map_name = o.map_file;
  } else {
    sim::Scenario s;
    s.world_file = sim::ResolveDataFile(o.world, "worlds", cwd);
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

  if (!o.json)
    std::printf("bench mcl: %s (loaded/built in %.2f s), %d-beam scans, %d threads, laser of %s; a fresh cloud for "
                "each update's scan: tracking %.2f m / %.1f deg around its true pose, global uniform over "
                "[%g, %g] x [%g, %g] m (sigma %.2f m, log-likelihood x %.2f, annealed)\n",
                map_name.c_str(), load_s, o.scan_beams, params.threads, robot.name.c_str(), o.tracking_sigma_m,
                o.tracking_sigma_yaw_deg, params.global_region.min_x_m, params.global_region.max_x_m,
                params.global_region.min_y_m, params.global_region.max_y_m, params.global_model.sigma_m,
                params.global_model.log_likelihood_scale);
  auto print_case = [&](const sim::MclBenchCase& c) {
    if (o.json) return;
    // CPU time / threads is what the update would take with the cores to itself if every part of it ran in
    // parallel; the parts that do not (motion, resampling) keep the wall time above it even on idle cores. So a
    // target counts as met only when both the wall median and CPU / threads are within it (on a loaded machine
    // the wall time is inflated: re-run quiet before believing a MISSED that only the wall time gives).
    const double idle_ms = c.cpu_median_ms / params.threads;
    const double bound_ms = std::max(idle_ms, c.median_ms);
    std::string verdict;
    auto judge = [&](double target_ms, const char* target) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "  [target %s: %s (wall %.1f ms, CPU/%d %.1f ms)]", target,
                    bound_ms <= target_ms ? "met" : "MISSED", c.median_ms, params.threads, idle_ms);
      verdict = buf;
    };
    // Must-show 1 is the beam model's figure; the likelihood-field model is another model, not a faster walk.
    if (c.cloud == "tracking" && c.model == "beam" && c.particles == 1000 && c.beams == 181) judge(7.0, "<= 7 ms");
    if (c.cloud == "global" && c.particles == 500000) judge(1000.0, "<= 1 s");
    std::printf("  %-8s %-16s %7d particles x %3d beams: median %9.2f ms/update wall (mean %.2f, max %.2f, motion+terrain "
                "%.2f), CPU median %9.2f ms (mean %.2f; %.2f ms on %d idle cores), %6.2f M rays/s in the correction, "
                "time per particle x%.2f of the first, %d updates%s\n",
                c.cloud.c_str(), c.model.c_str(), c.particles, c.beams, c.median_ms, c.mean_ms, c.max_ms, c.predict_ms, c.cpu_median_ms,
                c.cpu_ms, idle_ms, params.threads, c.correct_rays_per_s / 1e6, c.time_per_particle_vs_first, c.updates,
                verdict.c_str());
    std::fflush(stdout);
  };
  const sim::MclBenchResult r = sim::RunMclBench(map, params, print_case);
  // Per tracking particle count timed with both models (in turn, same clouds and scans): beam over field.
  nlohmann::json ratios = nlohmann::json::array();
  for (const sim::MclBenchCase& b : r.cases)
    for (const sim::MclBenchCase& f : r.cases)
      if (b.cloud == "tracking" && f.cloud == "tracking" && b.particles == f.particles && b.model == "beam" &&
          f.model == "likelihood_field" && f.median_ms > 0 && f.cpu_median_ms > 0) {
        ratios.push_back({{"particles", b.particles}, {"beam_over_field_wall", b.median_ms / f.median_ms},
                          {"beam_over_field_cpu", b.cpu_median_ms / f.cpu_median_ms}});
        if (!o.json)
          std::printf("  tracking %d particles: beam / likelihood_field = x%.2f wall median (%.2f / %.2f ms), x%.2f CPU "
                      "median (%.2f / %.2f ms), timed in turn on the same clouds and scans\n",
                      b.particles, b.median_ms / f.median_ms, b.median_ms, f.median_ms, b.cpu_median_ms / f.cpu_median_ms,
                      b.cpu_median_ms, f.cpu_median_ms);
      }
  if (!o.json) {
    if (r.field_bytes > 0)
      std::printf("  distance field of the likelihood-field model: built in %.2f s wall, %.2f s CPU, %.1f MB\n",
                  r.field_build_s, r.field_build_cpu_s, r.field_bytes / 1e6);
    std::printf("%s\n", MachineLoadLine(r.load).c_str());
    return;
  }
  nlohmann::json results = nlohmann::json::array();
  for (const sim::MclBenchCase& c : r.cases)
    results.push_back({{"cloud", c.cloud}, {"model", c.model}, {"particles", c.particles}, {"beams", c.beams}, {"updates", c.updates},
                       {"median_ms_per_update", c.median_ms}, {"ms_per_update", c.mean_ms},
                       {"max_ms_per_update", c.max_ms}, {"cpu_ms_per_update", c.cpu_ms},
                       {"cpu_median_ms_per_update", c.cpu_median_ms},
                       {"idle_machine_estimate_ms", c.cpu_median_ms / params.threads}, {"predict_ms", c.predict_ms},
                       {"correct_rays_per_s", c.correct_rays_per_s},
                       {"time_per_particle_vs_first", c.time_per_particle_vs_first}});
  nlohmann::json j = {{"map", map_name},       {"map_load_or_build_s", load_s}, {"threads", params.threads},
                      {"scan_beams", o.scan_beams}, {"robot", robot.name},
                      {"tracking_sigma_m", o.tracking_sigma_m}, {"tracking_sigma_yaw_deg", o.tracking_sigma_yaw_deg},
                      {"global_region", o.global_region},           {"results", results},
                      {"field_build_s", r.field_build_s}, {"field_build_cpu_s", r.field_build_cpu_s},
                      {"field_bytes", r.field_bytes}, {"tracking_models", o.models},
                      {"tracking_model_ratios", ratios}};
  AddMachineLoadJson(j, r.load);
  std::cout << j.dump(2) << "\n";
}

}  // namespace

void RegisterMclCommands(CLI::App& /*app*/, CLI::App& bench, CliContext& /*ctx*/) {
  auto opts = std::make_shared<BenchMclOptions>();
  CLI::App* cmd = bench.add_subcommand("mcl", "ms per MCL update (wall and CPU) on the campus MLS map: tracking and global clouds, each with its own scan");
  cmd->add_option("--map", opts->map_file, "map file (default: campus MLS from geometry, built once into the cache)");
  cmd->add_option("--world", opts->world, "world to build the map of when --map is not given")->capture_default_str();
  cmd->add_option("--robot", opts->robot, "robot whose laser mount the scans use")->capture_default_str();
  cmd->add_option("--cell", opts->cell_m, "cell size of the built map [m]")->capture_default_str();
  cmd->add_option("--particles", opts->particles, "tracking-cloud particle counts to time")->capture_default_str();
  cmd->add_option("--global-particles", opts->global_particles, "global-cloud particle counts to time (0: none)")
      ->capture_default_str();
  cmd->add_option("--beams", opts->beams, "beams weighed per tracking update")->capture_default_str();
  cmd->add_option("--scan-beams", opts->scan_beams, "beams per scan")->capture_default_str();
  cmd->add_option("--global-beams", opts->global_beams, "beams weighed per global update (campus_global: 40)")
      ->capture_default_str();
  cmd->add_option("--tracking-sigma", opts->tracking_sigma_m, "x-y spread of the tracking cloud [m]")->capture_default_str();
  cmd->add_option("--tracking-sigma-yaw", opts->tracking_sigma_yaw_deg, "yaw spread of the tracking cloud [deg]")
      ->capture_default_str();
  cmd->add_option("--global-region", opts->global_region, "region of the global cloud: min_x min_y max_x max_y [m]")
      ->expected(4)
      ->capture_default_str();
  cmd->add_option("--global-models", opts->global_models,
                  "models of the global clouds: beam (campus_global's), likelihood_field (campus_global_field's start)")
      ->capture_default_str();
  cmd->add_option("--models", opts->models,
                  "models of the tracking clouds, timed in turn on the same clouds and scans: beam, likelihood_field "
                  "(campus_tracking_field's model); e.g. --models beam,likelihood_field")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--threads", opts->threads, "threads (0: all)")->capture_default_str();
  cmd->add_option("--seconds", opts->seconds_per_size, "time budget per particle count [s]")->capture_default_str();
  cmd->add_flag("--json", opts->json, "machine-readable output");
  cmd->callback([opts] {
    if (!(opts->cell_m > 0)) throw InputError("--cell", 0, "", "must be positive");
    BenchMcl(*opts);
  });
}

}  // namespace simloc::cli
