// simloc bench mcl: milliseconds per MCL update (sim/bench/mcl_bench.h) on the campus MLS map at 0.1 m
// (loaded, or built once into the map cache), for 1,000 particles and the scaling to 100,000 and 500,000, with
// the laser mounted as the robot file says. This file parses the options, loads the map and the robot, runs
// the engine and prints.
#include <omp.h>

#include <chrono>
#include <cstdio>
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
  std::vector<int> particles = {1000, 100000, 500000};
  int beams = 181;
  int threads = 0;
  double seconds_per_size = 2.0;
  bool json = false;
};

void BenchMcl(const BenchMclOptions& o) {
  const std::filesystem::path cwd = std::filesystem::current_path();
  const sim::RobotDescription robot = sim::LoadRobot(sim::ResolveDataFile(o.robot, "robots", cwd));
  sim::MclBenchParams params;
  params.particles = o.particles;
  params.beams = o.beams;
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
    std::printf("bench mcl: %s (loaded/built in %.2f s), %d beams per scan, %d threads, laser of %s\n",
                map_name.c_str(), load_s, o.beams, params.threads, robot.name.c_str());
  auto print_case = [&](const sim::MclBenchCase& c) {
    if (o.json) return;
    // CPU time / threads is what the update would take with the cores to itself (the machine is shared).
    const double idle_ms = c.cpu_ms / params.threads;
    std::printf("  %7d particles x %d beams: median %9.2f ms/update wall (mean %.2f, max %.2f, motion+terrain "
                "%.2f), %9.2f ms CPU (%.2f ms on %d idle cores), %6.2f M rays/s in the correction, time per "
                "particle x%.2f of the first, %d updates%s\n",
                c.particles, o.beams, c.median_ms, c.mean_ms, c.max_ms, c.predict_ms, c.cpu_ms, idle_ms,
                params.threads, c.correct_rays_per_s / 1e6, c.time_per_particle_vs_first, c.updates,
                c.particles == 1000
                    ? (c.median_ms <= 15.0 ? "  [target <= 15 ms (median): met]" : "  [target <= 15 ms (median): MISSED]")
                    : "");
    std::fflush(stdout);
  };
  const sim::MclBenchResult r = sim::RunMclBench(map, params, print_case);
  if (!o.json) {
    std::printf("%s\n", MachineLoadLine(r.load).c_str());
    return;
  }
  nlohmann::json results = nlohmann::json::array();
  for (const sim::MclBenchCase& c : r.cases)
    results.push_back({{"particles", c.particles}, {"beams", o.beams}, {"updates", c.updates},
                       {"median_ms_per_update", c.median_ms}, {"ms_per_update", c.mean_ms},
                       {"max_ms_per_update", c.max_ms}, {"cpu_ms_per_update", c.cpu_ms},
                       {"idle_machine_estimate_ms", c.cpu_ms / params.threads}, {"predict_ms", c.predict_ms},
                       {"correct_rays_per_s", c.correct_rays_per_s},
                       {"time_per_particle_vs_first", c.time_per_particle_vs_first}});
  nlohmann::json j = {{"map", map_name},       {"map_load_or_build_s", load_s}, {"threads", params.threads},
                      {"beams", o.beams},      {"robot", robot.name},           {"results", results}};
  AddMachineLoadJson(j, r.load);
  std::cout << j.dump(2) << "\n";
}

}  // namespace

void RegisterMclCommands(CLI::App& /*app*/, CLI::App& bench, CliContext& /*ctx*/) {
  auto opts = std::make_shared<BenchMclOptions>();
  CLI::App* cmd = bench.add_subcommand("mcl", "ms per MCL update on the campus MLS map (1,000 to 500,000 particles)");
  cmd->add_option("--map", opts->map_file, "map file (default: campus MLS from geometry, built once into the cache)");
  cmd->add_option("--world", opts->world, "world to build the map of when --map is not given")->capture_default_str();
  cmd->add_option("--robot", opts->robot, "robot whose laser mount the scans use")->capture_default_str();
  cmd->add_option("--cell", opts->cell_m, "cell size of the built map [m]")->capture_default_str();
  cmd->add_option("--particles", opts->particles, "particle counts to time")->capture_default_str();
  cmd->add_option("--beams", opts->beams, "beams per scan")->capture_default_str();
  cmd->add_option("--threads", opts->threads, "threads (0: all)")->capture_default_str();
  cmd->add_option("--seconds", opts->seconds_per_size, "time budget per particle count [s]")->capture_default_str();
  cmd->add_flag("--json", opts->json, "machine-readable output");
  cmd->callback([opts] {
    if (!(opts->cell_m > 0)) throw InputError("--cell", 0, "", "must be positive");
    BenchMcl(*opts);
  });
}

}  // namespace simloc::cli
