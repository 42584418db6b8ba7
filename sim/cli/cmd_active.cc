// simloc bench active: the time of one active-MCL tilt decision (sim/bench/active_bench.h) on the campus MLS
// map at 0.1 m for 1,000 (tracking cloud), 100,000 and 500,000 particles (global), split into clustering,
// casting and scoring, and the fast mode's agreement with the exact one. Tilts: positive turns the beam plane
// down. This file parses the options, loads the map and the robot, runs the engine and prints.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "localizer/common/input_error.h"
#include "localizer/map/map_io.h"
#include "sim/bench/active_bench.h"
#include "sim/cli/bench_report.h"
#include "sim/cli/commands.h"
#include "sim/common/data_paths.h"
#include "sim/evaluation/localizer_map.h"
#include "sim/robot/robot_loader.h"
#include "sim/scenario/localizer_config.h"
#include "sim/scenario/scenario.h"
#include "sim/world/world_loader.h"

namespace simloc::cli {
namespace {

struct BenchActiveOptions {
  std::string map_file;
  std::string world = "campus";
  std::string robot = "pioneer2at";
  double cell_m = 0.1;
  std::vector<int> particles = {1000, 100000, 500000};
  int poses = 8;
  int beams_per_action = InformationGainParams{}.beams_per_action;
  int max_source_clusters = InformationGainParams{}.max_source_clusters;
  int max_clusters = InformationGainParams{}.max_clusters;
  int particle_casts = InformationGainParams{}.particle_casts;
  double refine_mass = InformationGainParams{}.refine_mass;
  int refine_max = InformationGainParams{}.refine_max_particles;
  int exact_max = 1000;
  int threads = 0;
  double cloud_sigma_xy_m = 0.3;
  double cloud_sigma_yaw_deg = 5.0;
  double attitude_sigma_deg = 0.0;
  bool terrain_attitude = false;
  bool shared_attitude = false;
  int distinct = 0;
  bool compare_old = false;
  bool json = false;
};

// --compare-old, one mode: the old path's CPU against the new one's (new_cpu_ms) and how the gains compare.
void PrintOldPath(const char* mode, const sim::OldPathComparison& c, double new_cpu_ms) {
  if (c.decisions == 0) return;
  std::printf("           %s mode, old path (per-beam logs summed): CPU %.2f ms/decision, new/old %.3f; gains "
              "bit-identical in %d, same action in %d of %d decisions, max relative gain difference %.2g\n",
              mode, c.old_cpu_ms, new_cpu_ms / c.old_cpu_ms, c.identical, c.same_choice, c.decisions,
              c.gain_rel_diff_max);
}

nlohmann::json OldPathJson(const sim::OldPathComparison& c) {
  return {{"decisions", c.decisions},
          {"old_cpu_ms_per_decision", c.old_cpu_ms},
          {"identical_decisions", c.identical},
          {"same_action_decisions", c.same_choice},
          {"gain_rel_diff_max", c.gain_rel_diff_max}};
}

void BenchActive(const BenchActiveOptions& o) {
  const std::filesystem::path cwd = std::filesystem::current_path();
  const sim::RobotDescription robot = sim::LoadRobot(sim::ResolveDataFile(o.robot, "robots", cwd));
  sim::ActiveBenchParams params;
  params.particles = o.particles;
  params.poses = o.poses;
  params.exact_max_particles = o.exact_max;
  params.gain.beams_per_action = o.beams_per_action;
  params.gain.max_source_clusters = o.max_source_clusters;
  params.gain.max_clusters = o.max_clusters;
  params.gain.particle_casts = o.particle_casts;
  params.gain.refine_mass = o.refine_mass;
  params.gain.refine_max_particles = o.refine_max;
  params.cloud_sigma_xy_m = o.cloud_sigma_xy_m;
  params.cloud_sigma_yaw_rad = o.cloud_sigma_yaw_deg * M_PI / 180.0;
  params.attitude_sigma_rad = o.attitude_sigma_deg * M_PI / 180.0;
  params.level_attitude = !o.terrain_attitude;
  params.shared_attitude = o.shared_attitude;
  params.distinct_particles = o.distinct;
  params.compare_old = o.compare_old;
  params.beam.threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  params.laser.T_base_pantilt = robot.pan_tilt.T_base_pantilt;
  params.laser.T_pantilt_laser = robot.pan_tilt.T_pantilt_laser;
  params.laser.beams = robot.laser.beams;
  params.laser.fov_rad = robot.laser.fov_rad;
  params.laser.max_range_m = robot.laser.max_range_m;
  params.ValidateOrThrow();

  std::shared_ptr<const Map> map;
  std::string map_name;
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
  if (!o.json)
    std::printf("bench active: %s, 11 tilts -20..+10 deg (positive: beam plane down), %d beams per action, %d "
                "threads, %d poses per size; fast mode: %d casts, refine mass %.3g, up to %d refined particles\n",
                map_name.c_str(), o.beams_per_action, params.beam.threads, o.poses, o.particle_casts,
                o.refine_mass, o.refine_max);
  std::vector<double> tilts_deg;
  for (int deg = -20; deg <= 10; deg += 3) tilts_deg.push_back(deg);
  auto print_case = [&](const sim::ActiveBenchCase& c) {
    if (o.json) return;
    std::printf("  %7d particles (%s, %.0f clusters): median %8.2f ms/decision = clustering %.2f + casting %.2f + "
                "scoring %.2f (fast mode, %.3f of the weight covered)%s\n",
                c.particles, c.global ? "global" : "tracking", c.clusters_mean, c.total_ms, c.clustering_ms,
                c.casting_ms, c.scoring_ms, c.covered_weight_mean,
                c.particles == 1000 ? (c.total_ms <= 20.0 ? "  [target <= 20 ms: met]" : "  [target <= 20 ms: MISSED]")
                                    : "");
    std::printf("           CPU %.2f ms/decision (all threads, without clustering); %.0f casting poses of which %.0f "
                "refined particles; %.0f distinct poses cast\n",
                c.cpu_ms, c.casting_poses_mean, c.refined_particles_mean, c.distinct_casting_poses_mean);
    PrintOldPath("fast", c.fast_vs_old, c.cpu_ms);
    PrintOldPath("exact", c.exact_vs_old, c.exact_cpu_ms);
    if (c.exact_decisions > 0) {
      std::printf("           exact mode %.2f ms (CPU %.2f ms); fast picks the exact action in %.0f %% of %d decisions, "
                  "|gain error| mean %.4f max %.4f nats, exact gain lost by the fast choice %.4f nats\n",
                  c.exact_total_ms, c.exact_cpu_ms, 100.0 * c.same_action_share, c.exact_decisions,
                  c.gain_abs_error_mean, c.gain_abs_error_max, c.chosen_gain_loss_mean);
      std::printf("           tilt [deg, + down]:   exact chose  fast chose  mean exact gain [nats]  returns  ground returns\n");
      for (std::size_t a = 0; a < c.exact_choices.size(); ++a)
        std::printf("           %+6.1f             %8d  %10d  %22.3f  %7.2f  %14.2f\n", tilts_deg[a], c.exact_choices[a],
                    c.fast_choices[a], c.exact_gain_mean[a], c.return_share[a], c.ground_share[a]);
    }
    std::fflush(stdout);
  };
  const sim::ActiveBenchResult r = sim::RunActiveBench(map, params, print_case);
  if (!o.json) {
    std::printf("%s\n", MachineLoadLine(r.load).c_str());
    return;
  }
  nlohmann::json results = nlohmann::json::array();
  for (const sim::ActiveBenchCase& c : r.cases) {
    nlohmann::json j = {{"particles", c.particles},          {"init", c.global ? "global" : "tracking"},
                        {"decisions", c.decisions},          {"clusters_mean", c.clusters_mean},
                        {"median_ms_per_decision", c.total_ms}, {"clustering_ms", c.clustering_ms},
                        {"casting_ms", c.casting_ms},        {"scoring_ms", c.scoring_ms},
                        {"covered_weight_mean", c.covered_weight_mean}, {"cpu_ms_per_decision", c.cpu_ms},
                        {"casting_poses_mean", c.casting_poses_mean},
                        {"refined_particles_mean", c.refined_particles_mean},
                        {"distinct_casting_poses_mean", c.distinct_casting_poses_mean}};
    if (c.fast_vs_old.decisions > 0) j["fast_vs_old"] = OldPathJson(c.fast_vs_old);
    if (c.exact_vs_old.decisions > 0) j["exact_vs_old"] = OldPathJson(c.exact_vs_old);
    if (c.exact_decisions > 0) {
      j["exact_median_ms_per_decision"] = c.exact_total_ms;
      j["fast_same_action_share"] = c.same_action_share;
      j["fast_gain_abs_error_mean_nats"] = c.gain_abs_error_mean;
      j["fast_gain_abs_error_max_nats"] = c.gain_abs_error_max;
      j["fast_chosen_gain_loss_mean_nats"] = c.chosen_gain_loss_mean;
      j["exact_cpu_ms_per_decision"] = c.exact_cpu_ms;
      nlohmann::json per = nlohmann::json::array();
      for (std::size_t a = 0; a < c.exact_choices.size(); ++a)
        per.push_back({{"tilt_deg", tilts_deg[a]}, {"exact_chose", c.exact_choices[a]}, {"fast_chose", c.fast_choices[a]},
                       {"exact_gain_mean_nats", c.exact_gain_mean[a]}, {"return_share", c.return_share[a]},
                       {"ground_return_share", c.ground_share[a]}});
      j["per_action"] = per;
    }
    results.push_back(j);
  }
  nlohmann::json j = {{"map", map_name},
                      {"actions", r.actions},
                      {"tilt_sign", "positive tilts the beam plane down"},
                      {"beams_per_action", o.beams_per_action},
                      {"max_source_clusters", o.max_source_clusters},
                      {"max_clusters", o.max_clusters},
                      {"particle_casts", o.particle_casts},
                      {"refine_mass", o.refine_mass},
                      {"refine_max_particles", o.refine_max},
                      {"threads", params.beam.threads},
                      {"robot", robot.name},
                      {"results", results}};
  AddMachineLoadJson(j, r.load);
  std::cout << j.dump(2) << "\n";
}

}  // namespace

void RegisterActiveCommands(CLI::App& /*app*/, CLI::App& bench, CliContext& /*ctx*/) {
  auto opts = std::make_shared<BenchActiveOptions>();
  CLI::App* cmd = bench.add_subcommand("active", "ms per active-MCL tilt decision (11 tilts; 1,000 to 500,000 particles)");
  cmd->add_option("--map", opts->map_file, "map file (default: campus MLS from geometry, built once into the cache)");
  cmd->add_option("--world", opts->world, "world to build the map of when --map is not given")->capture_default_str();
  cmd->add_option("--robot", opts->robot, "robot whose pan/tilt geometry and laser the actions use")->capture_default_str();
  cmd->add_option("--cell", opts->cell_m, "cell size of the built map [m]")->capture_default_str();
  cmd->add_option("--particles", opts->particles, "particle counts to time")->capture_default_str();
  cmd->add_option("--poses", opts->poses, "random poses (decisions) per particle count")->capture_default_str();
  cmd->add_option("--beams-per-action", opts->beams_per_action, "beams cast per action")->capture_default_str();
  cmd->add_option("--max-source-clusters", opts->max_source_clusters, "clusters giving hypothetical measurements")
      ->capture_default_str();
  cmd->add_option("--max-clusters", opts->max_clusters, "fast mode: particle-side clusters")->capture_default_str();
  cmd->add_option("--particle-casts", opts->particle_casts, "fast mode: groups (casting poses)")->capture_default_str();
  cmd->add_option("--refine-mass", opts->refine_mass, "fast mode: posterior mass at which a group is refined")
      ->capture_default_str();
  cmd->add_option("--refine-max", opts->refine_max, "fast mode: refined particles at most (0: no refinement)")
      ->capture_default_str();
  cmd->add_option("--exact-max", opts->exact_max, "run the exact mode (and the agreement) up to this many particles")
      ->capture_default_str();
  cmd->add_option("--threads", opts->threads, "threads (0: all)")->capture_default_str();
  cmd->add_option("--cloud-sigma-xy", opts->cloud_sigma_xy_m, "tracking clouds: x-y spread [m]")->capture_default_str();
  cmd->add_option("--cloud-sigma-yaw-deg", opts->cloud_sigma_yaw_deg, "tracking clouds: heading spread [deg]")
      ->capture_default_str();
  cmd->add_flag("--terrain-attitude", opts->terrain_attitude,
                "tracking clouds: roll and pitch from the map's surface normal (default: level)");
  cmd->add_option("--attitude-sigma-deg", opts->attitude_sigma_deg,
                  "tracking clouds: per-particle roll and pitch noise, as the filter's terrain follower adds [deg] "
                  "(needs --terrain-attitude)")
      ->capture_default_str();
  cmd->add_flag("--shared-attitude", opts->shared_attitude,
                "evaluate the gains with every particle at the cloud's mean roll and pitch (the policy's attitude: shared)");
  cmd->add_option("--distinct", opts->distinct,
                  "tracking clouds: only this many distinct particles, the rest copies of them (a resampled filter "
                  "cloud; 0: all distinct)")
      ->capture_default_str();
  cmd->add_flag("--compare-old", opts->compare_old,
                "also run each decision the old way (per-beam logs summed per action): CPU ratio, same action, "
                "gain difference");
  cmd->add_flag("--json", opts->json, "machine-readable output");
  cmd->callback([opts] {
    if (opts->attitude_sigma_deg > 0.0 && !opts->terrain_attitude)
      throw InputError("--attitude-sigma-deg", 0, "", "needs --terrain-attitude");
    if (!(opts->cell_m > 0)) throw InputError("--cell", 0, "", "must be positive");
    BenchActive(*opts);
  });
}

}  // namespace simloc::cli
