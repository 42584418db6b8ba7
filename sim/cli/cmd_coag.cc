// simloc coag table: the COAG paper's Table I on a world (sim/coag/coag_table.h), optionally with the Fig. 9
// picture of one sweep; simloc bench coag: extraction speed and one MCL cycle with the COAG model
// (sim/coag/coag_bench.h). This file parses the options, loads world, robot and maps, runs and prints.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/bench/machine_load.h"
#include "sim/cli/bench_report.h"
#include "sim/cli/commands.h"
#include "sim/coag/coag_bench.h"
#include "sim/coag/coag_table.h"
#include "sim/common/data_paths.h"
#include "sim/evaluation/localizer_map.h"
#include "sim/robot/robot_loader.h"
#include "sim/scenario/localizer_config.h"
#include "sim/world/world_loader.h"

namespace simloc::cli {
namespace {

struct CoagCommonOptions {
  std::string world = "campus";
  std::string robot = "pioneer2at";
  std::string map = "aerial";  // aerial | exact-aerial | mls
  double tilt_from_deg = 0.0, tilt_to_deg = -45.0, tilt_step_deg = 1.0;
  double epsilon_m = CoagParams{}.epsilon_m;
  double partition_deg = 2.0;
  std::string beam_point = "run_lowest";  // run_lowest | nearest (CoagParams::beam_point)
  bool overhang_run_is_nco = CoagParams{}.overhang_run_is_nco;
  int min_co_run_points = CoagParams{}.min_co_run_points;
  bool under_surface_is_nco = CoagParams{}.under_surface_is_nco;
  double under_surface_cell_m = CoagParams{}.under_surface_cell_m;
  double under_surface_clearance_m = CoagParams{}.under_surface_clearance_m;
  double under_surface_end_margin_m = CoagParams{}.under_surface_end_margin_m;
  double under_surface_spread_m = CoagParams{}.under_surface_spread_m;
  double min_pco_rise_deg = CoagParams{}.min_pco_rise_deg;
  uint64_t seed = 1;
  int threads = 0;
  bool json = false;
};

struct CoagTableOptions : CoagCommonOptions {
  int poses = 1000;
  std::string picture;
  int picture_pose = 0;
  std::string dump_beams;
  int dump_poses = 5;
  std::vector<double> dump_at;  // x, y, yaw_deg
};

struct CoagBenchOptions : CoagCommonOptions {
  std::vector<int> particles = {1000, 100000};
  int cycles = 5;
  int sweeps = 20;
};

struct Loaded {
  sim::Scenario scenario;  // world only
  sim::RobotDescription robot;
  std::shared_ptr<const Map> ground, reference;
  std::string reference_name;
};

void AddCommonOptions(CLI::App* cmd, CoagCommonOptions& o) {
  cmd->add_option("--world", o.world, "world name or file")->capture_default_str();
  cmd->add_option("--robot", o.robot, "robot whose laser and pan/tilt mount are simulated")->capture_default_str();
  cmd->add_option("--map", o.map, "reference map: aerial (survey with errors), exact-aerial, mls (exact, the control)")
      ->check(CLI::IsMember({"aerial", "exact-aerial", "mls"}))
      ->capture_default_str();
  cmd->add_option("--tilt-from-deg", o.tilt_from_deg, "sweep start tilt (negative = up)")->capture_default_str();
  cmd->add_option("--tilt-to-deg", o.tilt_to_deg, "sweep end tilt")->capture_default_str();
  cmd->add_option("--tilt-step-deg", o.tilt_step_deg, "tilt step between scans")->capture_default_str();
  cmd->add_option("--epsilon", o.epsilon_m, "Algorithm 1 margin epsilon [m]")->capture_default_str();
  cmd->add_option("--partition-deg", o.partition_deg, "partition width alpha [deg]")->capture_default_str();
  cmd->add_option("--beam-point", o.beam_point, "point a feature's beam goes to: run_lowest (of its same-r run) or nearest")
      ->check(CLI::IsMember({"run_lowest", "nearest"}))
      ->capture_default_str();
  cmd->add_option("--overhang-run-nco", o.overhang_run_is_nco, "a same-r run that began under an overhang stays NCO (true/false)")
      ->capture_default_str();
  cmd->add_option("--min-co-run", o.min_co_run_points, "CO needs its nearest surface hit by this many tilts")
      ->capture_default_str();
  cmd->add_option("--under-surface-nco", o.under_surface_is_nco,
                  "a CO/PCO beam that passes under a surface the sweep saw above its path becomes NCO (true/false)")
      ->capture_default_str();
  cmd->add_option("--under-surface-cell", o.under_surface_cell_m, "cell of that test's overhead grid [m]")->capture_default_str();
  cmd->add_option("--under-surface-clearance", o.under_surface_clearance_m, "a point this far above the beam blocks it [m]")
      ->capture_default_str();
  cmd->add_option("--under-surface-end-margin", o.under_surface_end_margin_m, "the last part of the path not tested [m]")
      ->capture_default_str();
  cmd->add_option("--under-surface-spread", o.under_surface_spread_m, "a cell's highest point also counts this far around [m]")
      ->capture_default_str();
  cmd->add_option("--min-pco-rise", o.min_pco_rise_deg, "a PCO run rising by less than this [deg] becomes UN (0: off)")
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "seed of the poses and the laser noise")->capture_default_str();
  cmd->add_option("--threads", o.threads, "threads (0: all)")->capture_default_str();
  cmd->add_flag("--json", o.json, "machine-readable output");
}

sim::CoagTableParams SweepParams(const CoagCommonOptions& o) {
  sim::CoagTableParams p;
  p.tilt_from_rad = DegToRad(o.tilt_from_deg);
  p.tilt_to_rad = DegToRad(o.tilt_to_deg);
  p.tilt_step_rad = DegToRad(o.tilt_step_deg);
  p.coag.epsilon_m = o.epsilon_m;
  p.coag.partition_rad = DegToRad(o.partition_deg);
  p.coag.beam_point = o.beam_point == "nearest" ? CoagParams::BeamPoint::kNearest : CoagParams::BeamPoint::kRunLowest;
  p.coag.overhang_run_is_nco = o.overhang_run_is_nco;
  p.coag.min_co_run_points = o.min_co_run_points;
  p.coag.under_surface_is_nco = o.under_surface_is_nco;
  p.coag.under_surface_cell_m = o.under_surface_cell_m;
  p.coag.under_surface_clearance_m = o.under_surface_clearance_m;
  p.coag.under_surface_end_margin_m = o.under_surface_end_margin_m;
  p.coag.under_surface_spread_m = o.under_surface_spread_m;
  p.coag.min_pco_rise_deg = o.min_pco_rise_deg;
  p.seed = o.seed;
  p.threads = o.threads;
  return p;
}

Loaded Load(const CoagCommonOptions& o) {
  const std::filesystem::path cwd = std::filesystem::current_path();
  Loaded l;
  l.robot = sim::LoadRobot(sim::ResolveDataFile(o.robot, "robots", cwd));
  l.scenario.world_file = sim::ResolveDataFile(o.world, "worlds", cwd);
  l.scenario.world = sim::LoadWorld(l.scenario.world_file);
  l.scenario.source = l.scenario.world_file;
  std::ostream* log = o.json ? nullptr : &std::cerr;
  sim::MapSpec mls;
  mls.kind = "mls";
  mls.source = "geometry";
  mls.cell_m = 0.1;
  mls.cache_dir = sim::DefaultMapCacheDir();
  l.ground = sim::LoadLocalizerMap(mls, l.scenario, log);
  if (o.map == "mls") {
    l.reference = l.ground;
    l.reference_name = "mls geometry 0.1 m (exact, control)";
  } else {
    sim::MapSpec aerial;
    aerial.kind = "elevation";
    aerial.source = o.map == "aerial" ? "aerial" : "geometry";
    aerial.cell_m = 0.25;
    aerial.cache_dir = mls.cache_dir;
    l.reference = sim::LoadLocalizerMap(aerial, l.scenario, log);
    l.reference_name = o.map == "aerial" ? "elevation aerial 0.25 m (survey errors)" : "elevation exact aerial 0.25 m";
  }
  return l;
}

nlohmann::json StatsJson(const sim::CoagErrorStats& s, double bin_m) {
  return {{"beams", s.beams}, {"mean_abs_error_m", s.mean_abs_m}, {"median_abs_error_m", s.median_abs_m},
          {"histogram_bin_m", bin_m}, {"histogram", s.histogram}};
}

// One CSV row per beam of the first --dump-poses poses (docs/coag.md, "Diagnosing the prediction errors").
void WriteBeamDump(const CoagTableOptions& o, const Loaded& l, const sim::WorldRaycaster& caster,
                   const sim::CoagTableParams& params) {
  const std::vector<sim::CoagBeamRecord> beams =
      sim::DumpCoagBeams(caster, l.robot, *l.ground, *l.reference, params, 0, std::min(o.dump_poses, params.poses),
                         o.dump_at.empty() ? std::nullopt
                                           : std::optional<Eigen::Isometry3d>(sim::TerrainPose(
                                                 l.scenario.world, *l.ground, o.dump_at[0], o.dump_at[1], DegToRad(o.dump_at[2]))));
  std::FILE* f = std::fopen(o.dump_beams.c_str(), "w");
  if (!f) throw InputError(o.dump_beams, 0, "--dump-beams", "cannot write the file");
  std::fprintf(f, "pose,class,scan,measured_m,predicted_m,ox,oy,oz,dx,dy,dz,world_hit,cell_i,cell_j,cell_height_m\n");
  for (const sim::CoagBeamRecord& b : beams)
    std::fprintf(f, "%d,%s,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.5f,%.5f,%.5f,%s,%d,%d,%.3f\n", b.pose,
                 b.cls < 0 ? "unclassified" : CoagClassName(static_cast<CoagClass>(b.cls)), b.scan, b.measured_m,
                 b.predicted_m, b.origin_world.x(), b.origin_world.y(), b.origin_world.z(), b.direction_world.x(),
                 b.direction_world.y(), b.direction_world.z(), b.world_kind.c_str(), b.map_cell_i, b.map_cell_j,
                 b.map_cell_height_m);
  std::fclose(f);
}

void CoagTable(const CoagTableOptions& o) {
  sim::CoagTableParams params = SweepParams(o);
  params.poses = o.poses;
  params.ValidateOrThrow();
  if (!o.dump_beams.empty() && o.dump_poses < 1) throw InputError("--dump-poses", 0, "", "must be >= 1");
  if (!o.picture.empty() && (o.picture_pose < 0 || o.picture_pose >= o.poses))
    throw InputError("--picture-pose", 0, "", "must be in [0, --poses)");
  const Loaded l = Load(o);
  const sim::WorldRaycaster caster(l.scenario.world);
  const auto start = std::chrono::steady_clock::now();
  const sim::CoagTableResult r = sim::RunCoagTable(caster, l.robot, *l.ground, *l.reference, params);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.picture.empty()) {
    const auto poses = sim::RandomTerrainPoses(caster, *l.ground, o.picture_pose + 1, params.seed);
    const Eigen::Isometry3d& T = poses[o.picture_pose];
    const sim::StandingSweep sweep =
        sim::SimulateStandingSweep(caster, l.robot, T, params, params.seed * 1000003ull + o.picture_pose);
    sim::WriteCoagSweepPicture(*l.reference, T, ClassifySweep(sweep.scans, sweep.context, params.coag), 20.0, o.picture);
  }
  const char* names[kNumCoagClasses] = {"CO", "PCO", "NCO", "UN"};
  if (!o.dump_beams.empty()) WriteBeamDump(o, l, caster, params);
  if (o.json) {
    nlohmann::json classes = nlohmann::json::object();
    for (int k = 0; k < kNumCoagClasses; ++k) {
      nlohmann::json c = StatsJson(r.per_class[k], params.histogram_bin_m);
      c["share"] = r.share[k];
      classes[names[k]] = c;
    }
    nlohmann::json j = {{"world", l.scenario.world.name},
                        {"reference_map", l.reference_name},
                        {"poses", r.poses},
                        {"seed", params.seed},
                        {"sweep", {{"tilt_from_deg", o.tilt_from_deg}, {"tilt_to_deg", o.tilt_to_deg},
                                   {"tilt_step_deg", o.tilt_step_deg}, {"max_range_m", params.max_range_m}}},
                        {"coag", {{"partition_deg", o.partition_deg}, {"epsilon_m", o.epsilon_m}, {"beam_point", o.beam_point},
                                  {"overhang_run_is_nco", o.overhang_run_is_nco}, {"min_co_run_points", o.min_co_run_points},
                                  {"under_surface_is_nco", o.under_surface_is_nco},
                                  {"under_surface_cell_m", o.under_surface_cell_m},
                                  {"under_surface_clearance_m", o.under_surface_clearance_m},
                                  {"under_surface_end_margin_m", o.under_surface_end_margin_m},
                                  {"under_surface_spread_m", o.under_surface_spread_m},
                                  {"min_pco_rise_deg", o.min_pco_rise_deg}}},
                        {"sweep_points", r.sweep_points},
                        {"table", {{"co_pco", StatsJson(r.co_pco, params.histogram_bin_m)},
                                   {"all", StatsJson(r.all, params.histogram_bin_m)},
                                   {"nco_un", StatsJson(r.nco_un, params.histogram_bin_m)},
                                   {"unclassified_fixed_0deg", StatsJson(r.unclassified, params.histogram_bin_m)}}},
                        {"classes", classes},
                        {"paper_m", {{"co_pco", 1.51}, {"all", 2.61}, {"nco_un", 8.2}, {"unclassified", 5.75}}},
                        {"run_s", run_s}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("COAG Table I: %s, %d poses, reference %s, sweep %.0f..%.0f deg step %.1f, %.0f m max range\n",
              l.scenario.world.name.c_str(), r.poses, l.reference_name.c_str(), o.tilt_from_deg, o.tilt_to_deg,
              o.tilt_step_deg, params.max_range_m);
  std::printf("  mean |measured - predicted|      here      paper\n");
  std::printf("  CO and PCO points             %6.2f m    1.51 m  (%ld beams)\n", r.co_pco.mean_abs_m, r.co_pco.beams);
  std::printf("  CO, PCO, NCO and UN points    %6.2f m    2.61 m  (%ld)\n", r.all.mean_abs_m, r.all.beams);
  std::printf("  NCO and UN points             %6.2f m    8.2 m   (%ld)\n", r.nco_un.mean_abs_m, r.nco_un.beams);
  std::printf("  unclassified, fixed 0 deg     %6.2f m    5.75 m  (%ld)\n", r.unclassified.mean_abs_m, r.unclassified.beams);
  for (int k = 0; k < kNumCoagClasses; ++k)
    std::printf("  %-4s %5.1f %% of features, mean %.2f m, median %.2f m\n", names[k], 100 * r.share[k],
                r.per_class[k].mean_abs_m, r.per_class[k].median_abs_m);
  std::printf("  (%.1f s)\n", run_s);
}

void BenchCoag(const CoagBenchOptions& o) {
  sim::CoagBenchParams params;
  params.sweep = SweepParams(o);
  params.particles = o.particles;
  params.cycles = o.cycles;
  params.sweeps = o.sweeps;
  params.seed = o.seed;
  params.threads = o.threads;
  params.ValidateOrThrow();
  const Loaded l = Load(o);
  const sim::WorldRaycaster caster(l.scenario.world);
  const sim::MachineLoadMeter meter;
  const sim::CoagBenchResult r = sim::RunCoagBench(caster, l.robot, *l.ground, l.reference, params);
  const sim::MachineLoad load = meter.Finish();
  if (o.json) {
    nlohmann::json cycles = nlohmann::json::array();
    for (const sim::CoagCycleTiming& c : r.cycles)
      cycles.push_back({{"particles", c.particles}, {"median_ms", c.median_ms}, {"min_ms", c.min_ms},
                        {"max_ms", c.max_ms}, {"cpu_median_ms", c.cpu_median_ms}, {"median_feature_beams", c.median_beams}});
    nlohmann::json j = {{"world", l.scenario.world.name}, {"reference_map", l.reference_name},
                        {"threads", r.threads},
                        {"extraction", {{"sweeps", params.sweeps}, {"points_per_sweep_median", r.points_per_sweep_median},
                                        {"ms_per_sweep_median", r.extraction_ms_median},
                                        {"points_per_s", r.extraction_points_per_s}}},
                        {"mcl_cycle", cycles}};
    AddMachineLoadJson(j, load);
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("bench coag: %s, %s, %d threads\n", l.scenario.world.name.c_str(), l.reference_name.c_str(), r.threads);
  std::printf("  extraction: median %.0f points per sweep in %.3f ms = %.2f M points/s (one thread)\n",
              r.points_per_sweep_median, r.extraction_ms_median, r.extraction_points_per_s / 1e6);
  for (const sim::CoagCycleTiming& c : r.cycles)
    std::printf("  MCL cycle, %7d samples: median %.2f ms (min %.2f, max %.2f; CPU %.2f ms), %.0f feature beams%s\n",
                c.particles, c.median_ms, c.min_ms, c.max_ms, c.cpu_median_ms, c.median_beams,
                c.particles == 1000 ? (c.median_ms <= 10.0 ? "  [target <= 10 ms: met]" : "  [target <= 10 ms: MISSED]") : "");
  std::printf("%s\n", MachineLoadLine(load).c_str());
}

}  // namespace

void RegisterCoagCommands(CLI::App& app, CLI::App& bench, CliContext& /*ctx*/) {
  CLI::App* coag = app.add_subcommand("coag", "COAG feature experiments (the COAG paper)");
  coag->require_subcommand(1);
  auto table = std::make_shared<CoagTableOptions>();
  CLI::App* t = coag->add_subcommand("table", "Table I: feature range errors against the map at random poses");
  AddCommonOptions(t, *table);
  t->add_option("--poses", table->poses, "random drivable poses")->capture_default_str();
  t->add_option("--picture", table->picture, "PNG of one sweep's classified points over the map (Fig. 9)");
  t->add_option("--picture-pose", table->picture_pose, "which pose the picture shows")->capture_default_str();
  t->add_option("--dump-beams", table->dump_beams, "CSV of every beam of the first --dump-poses poses (diagnostics)");
  t->add_option("--dump-poses", table->dump_poses, "poses in --dump-beams")->capture_default_str();
  t->add_option("--dump-at", table->dump_at, "dump the one pose X Y YAW_DEG on the terrain instead")->expected(3);
  t->callback([table] { CoagTable(*table); });

  auto b = std::make_shared<CoagBenchOptions>();
  CLI::App* bc = bench.add_subcommand("coag", "COAG extraction points/s and one MCL cycle (1,000 and 100,000 samples)");
  AddCommonOptions(bc, *b);
  bc->add_option("--particles", b->particles, "sample counts")->capture_default_str();
  bc->add_option("--cycles", b->cycles, "timed MCL cycles per sample count")->capture_default_str();
  bc->add_option("--sweeps", b->sweeps, "sweeps whose extraction is timed")->capture_default_str();
  bc->callback([b] { BenchCoag(*b); });
}

}  // namespace simloc::cli
