// simloc run SCENARIO --out DIR: runs a scenario headless as fast as possible and records it (sim/recorder.h);
// simloc bench sim: the closed loop's speed on the campus loop (real-time factor, laser rays/s, time split;
// the engine is sim/bench/sim_bench.h).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/bench/sim_bench.h"
#include "sim/cli/bench_report.h"
#include "sim/cli/commands.h"
#include "sim/common/data_paths.h"
#include "sim/common/yaml_overrides.h"
#include "sim/evaluation/closed_loop_evaluation.h"
#include "sim/evaluation/expectation_checks.h"
#include "sim/evaluation/expectations.h"
#include "sim/physics/physics_world.h"
#include "sim/recording/output_folder.h"
#include "sim/recording/recorder.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_runner.h"

namespace simloc::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out_dir;
  std::optional<uint64_t> seed;
  std::optional<double> duration_s;
  std::string junit;
  bool quiet = false;
  bool force = false;  // --force: clear a used --out folder instead of refusing it
  int threads = 1;
  std::vector<std::string> set;  // --set key.path=value, in order
};

std::vector<sim::YamlOverride> ParseSets(const std::vector<std::string>& sets) {
  std::vector<sim::YamlOverride> overrides;
  for (const std::string& text : sets) overrides.push_back(sim::ParseYamlOverride(text));
  return overrides;
}

// Runs `f`; an input error about a key that --set changed says so. Its line is 0 when the key's value came from
// --set (the file's line would point at a value that is not there); errors about other keys keep their line.
template <typename F>
auto WithSetContext(const std::vector<sim::YamlOverride>& overrides, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    for (const sim::YamlOverride& o : overrides) {
      const bool same = e.key() == o.key_path || e.key().rfind(o.key_path + ".", 0) == 0;
      if (!e.key().empty() && (same || o.key_path.rfind(e.key() + ".", 0) == 0)) {
        throw InputError(e.file(), same ? 0 : e.line(), e.key(),
                         e.reason() + " (with --set " + o.key_path + "=" + o.value_yaml + ")");
      }
    }
    throw;
  }
}

void ApplyOverrides(sim::Scenario& s, std::optional<uint64_t> seed, std::optional<double> duration_s) {
  if (seed) s.seed = *seed;
  if (duration_s) {
    if (!(*duration_s > 0 && *duration_s <= sim::kMaxScenarioDurationS)) {
      throw InputError("--duration", 0, "", "must be positive and at most 1e6 s");
    }
    s.duration_s = *duration_s;
  }
}

nlohmann::json PoseJson(const Eigen::Isometry3d& T) {
  const Rpy rpy = RpyFromRotation(T.linear());
  const Eigen::Vector3d& t = T.translation();
  return {{"x_m", t.x()}, {"y_m", t.y()}, {"z_m", t.z()}, {"roll_deg", RadToDeg(rpy.roll_rad)},
          {"pitch_deg", RadToDeg(rpy.pitch_rad)}, {"yaw_deg", RadToDeg(rpy.yaw_rad)}};
}

// The configuration the run actually used (after overrides), so run.json alone says what was run.
nlohmann::json ConfigJson(const sim::Scenario& s) {
  const sim::RobotDescription& r = s.robot;
  nlohmann::json controller = {{"kind", sim::ControllerKindName(s.controller.kind)},
                                {"follow", s.controller.follow_estimate ? "estimate" : "ground_truth"}};
  if (s.controller.kind == sim::ControllerSpec::Kind::kVelocityScript) {
    controller["segments"] = s.controller.script.size();
  } else {
    const sim::RouteSpec& route = s.controller.route;
    controller["path"] = route.path_name;
    controller["points"] = route.points_m.size();
    controller["speed_mps"] = route.speed_mps;
    controller["loop"] = route.loop;
    controller["laps"] = route.laps;
    controller["lookahead_m"] = route.lookahead_m;
    if (s.controller.kind == sim::ControllerSpec::Kind::kStopScanGo) controller["every_m"] = s.controller.every_m;
  }
  return {
      {"name", s.name},
      {"file", s.source.string()},
      {"world", s.world.name},
      {"world_file", s.world_file.string()},
      {"robot", r.name},
      {"robot_file", s.robot_file.string()},
      {"seed", s.seed},
      {"duration_s", s.duration_s},
      {"physics_hz", s.physics_hz},
      {"start", PoseJson(s.T_world_base_start)},
      {"controller", controller},
      {"pan_tilt",
       {{"mode", sim::PanTiltModeName(s.pan_tilt.mode)},
        {"tilt_deg", RadToDeg(s.pan_tilt.tilt_rad)},
        {"sweep_from_deg", RadToDeg(s.pan_tilt.sweep_from_rad)},
        {"sweep_to_deg", RadToDeg(s.pan_tilt.sweep_to_rad)},
        {"rate_deg_s", RadToDeg(s.pan_tilt.rate_rps)}}},
      {"sensors",
       {{"laser",
         {{"beams", r.laser.beams}, {"fov_deg", RadToDeg(r.laser.fov_rad)}, {"rate_hz", r.laser.rate_hz},
          {"max_range_m", r.laser.max_range_m}, {"range_noise_m", r.laser.range_noise_m},
          {"dropout_probability", r.laser.dropout_probability}}},
        {"imu",
         {{"rate_hz", r.imu.rate_hz}, {"gyro_noise_density_rps_sqrt_hz", r.imu.gyro_noise_density_rps_sqrt_hz},
          {"gyro_bias_walk_rps_sqrt_s", r.imu.gyro_bias_walk_rps_sqrt_s},
          {"gyro_bias_initial_rps", r.imu.gyro_bias_initial_rps},
          {"accel_noise_density_mps2_sqrt_hz", r.imu.accel_noise_density_mps2_sqrt_hz},
          {"accel_bias_walk_mps2_sqrt_s", r.imu.accel_bias_walk_mps2_sqrt_s},
          {"accel_bias_initial_mps2", r.imu.accel_bias_initial_mps2},
          {"attitude_time_constant_s", r.imu.attitude_time_constant_s}}},
        {"odometry",
         {{"rate_hz", r.odometry.rate_hz}, {"encoder_ticks_per_rev", r.odometry.encoder_ticks_per_rev},
          {"scale_error_left", r.odometry.scale_error_left}, {"scale_error_right", r.odometry.scale_error_right},
          {"track_error", r.odometry.track_error}, {"noise_per_tick", r.odometry.noise_per_tick}}},
        {"pan_tilt",
         {{"max_rate_deg_s", RadToDeg(r.pan_tilt.max_rate_rps)},
          {"max_accel_deg_s2", RadToDeg(r.pan_tilt.max_accel_rps2)},
          {"encoder_resolution_deg", RadToDeg(r.pan_tilt.encoder_resolution_rad)},
          {"encoder_noise_deg", RadToDeg(r.pan_tilt.encoder_noise_rad)}}},
        {"camera",
         {{"enabled", r.camera.enabled}, {"rate_hz", r.camera.rate_hz}, {"width", r.camera.width_px},
          {"height", r.camera.height_px}, {"on_pan_tilt", r.camera.on_pan_tilt},
          {"pixel_noise", r.camera.pixel_noise}}}}},
      {"outputs",
       {{"points_ply", s.outputs.points_ply}, {"scans", s.outputs.scans}, {"scans_csv", s.outputs.scans_csv}}},
      {"has_localizer_section", s.localizer_section.has_value()},
      {"has_expect_section", s.expect_section.has_value()},
  };
}

nlohmann::json StatsJson(const sim::RunStats& st) {
  return {{"sim_time_s", st.sim_time_s},
          {"wall_time_s", st.wall_time_s},
          {"setup_wall_s", st.setup_wall_s},
          {"real_time_factor", st.real_time_factor()},
          {"steps", st.steps},
          {"scans", st.scans},
          {"imu_samples", st.imu_samples},
          {"odometry_samples", st.odometry_samples},
          {"images", st.images},
          {"requested_images", st.requested_images},
          {"ignored_image_requests", st.ignored_image_requests},
          {"ray_count", st.rays},
          {"laser_rays_per_s", st.laser_rays_per_s()},
          {"time_split_s",
           {{"physics", st.physics_wall_s},
            {"laser", st.laser_wall_s},
            {"localizer", st.localizer_wall_s},
            {"camera", st.camera_wall_s},
            {"other", st.other_wall_s()}}},
          {"route_progress_m", st.route_progress_m},
          {"route_done", st.route_done},
          {"obstacle_contact_steps", st.obstacle_contact_steps},
          {"person_contact_steps", st.person_contact_steps}};
}

nlohmann::json VersionsJson() {
  return {{"simloc", SIMLOC_VERSION},
          {"bullet", sim::BulletBuild().version},
          {"bullet_double_precision", sim::BulletBuild().double_precision},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION)},
          {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
          {"compiler", __VERSION__}};
}

void PrintProgress(const sim::RunStats& st, double duration_s) {
  std::fprintf(stderr, "\r[simloc run] t %7.1f / %.1f s  %6.1fx real time  route %7.1f m  ", st.sim_time_s,
               duration_s, st.real_time_factor(), st.route_progress_m);
  std::fflush(stderr);
}

void RunCommand(const RunOptions& o, CliContext& ctx) {
  const std::vector<sim::YamlOverride> sets = ParseSets(o.set);
  sim::Scenario scenario = WithSetContext(sets, [&] { return sim::LoadScenario(o.scenario, sets); });
  ApplyOverrides(scenario, o.seed, o.duration_s);
  // The localizer and its evaluation come from the scenario's localizer: and expect: sections
  // (sim/evaluation/closed_loop_evaluation.h); the expectations become more ExpectationResults.
  std::unique_ptr<sim::ClosedLoopEvaluation> evaluation =
      WithSetContext(sets, [&] { return sim::ClosedLoopEvaluation::Create(scenario, &std::cerr); });
  Localizer* localizer = evaluation ? evaluation->localizer() : nullptr;

  // After every input check: a bad file leaves no folder. Marked INCOMPLETE until the last file is written.
  const sim::OutputFolder folder = sim::OutputFolder::Prepare(o.out_dir, o.force, "simloc run " + o.scenario);
  sim::RecorderOptions rec_options;
  rec_options.scans = scenario.outputs.scans;
  rec_options.scans_csv = scenario.outputs.scans_csv;
  rec_options.points_ply = scenario.outputs.points_ply;
  rec_options.estimate = localizer != nullptr;
  sim::Recorder recorder(o.out_dir, rec_options);

  sim::RunnerParams params;
  params.laser_threads = o.threads;
  sim::ScenarioRunner runner(scenario, localizer, params);
  runner.AddSink(&recorder);
  if (evaluation) runner.AddSink(evaluation.get());
  const bool show_progress = !o.quiet && isatty(STDERR_FILENO);
  const double duration_s = scenario.duration_s;
  const sim::RunStats& st = runner.Run([&](const sim::RunStats& s) {
    if (show_progress) PrintProgress(s, duration_s);
  });
  if (show_progress) std::fputc('\n', stderr);
  recorder.Close();

  std::vector<sim::ExpectationResult> results;
  char msg[256];
  std::snprintf(msg, sizeof(msg), "simulated %.1f s in %.2f s wall (%.1fx real time), %s, route %.1f m",
                st.sim_time_s, st.wall_time_s, st.real_time_factor(),
                st.route_done ? "route finished" : "duration reached", st.route_progress_m);
  results.push_back({"run completed", true, msg, st.wall_time_s});
  // An unfinished route is a failed run (issue 14), not "duration reached".
  if (std::optional<sim::ExpectationResult> route = sim::RouteCompletedCheck(scenario, st.route_done, st.route_progress_m))
    results.push_back(*route);
  if (evaluation) {
    const auto checks = evaluation->Finish(o.out_dir, &std::cerr);
    results.insert(results.end(), checks.begin(), checks.end());
  }

  nlohmann::json run = {{"scenario", ConfigJson(scenario)},
                        {"seed", scenario.seed},
                        {"versions", VersionsJson()},
                        {"stats", StatsJson(st)},
                        {"sim_time_s", st.sim_time_s},
                        {"wall_time_s", st.wall_time_s},
                        {"real_time_factor", st.real_time_factor()},
                        {"ray_count", st.rays},
                        {"laser_rays_per_s", st.laser_rays_per_s()},
                        {"points_written", recorder.points_written()},
                        {"final_pose", PoseJson(runner.physics().T_world_base())},
                        {"expectations", nlohmann::json::array()}};
  for (const sim::ExpectationResult& r : results) {
    run["expectations"].push_back({{"name", r.name}, {"ok", r.ok}, {"message", r.message}});
  }
  recorder.WriteJson("run.json", run);
  if (!o.junit.empty()) sim::WriteJUnit(o.junit, scenario.name, results, st.wall_time_s);
  folder.MarkComplete();
  if (!o.quiet) std::cout << sim::FormatResults(results) << "outputs: " << o.out_dir << "\n";
  ctx.exit_code = sim::ExitCodeFor(results);
}

struct BenchOptions {
  std::string scenario;
  std::optional<double> duration_s;
  bool json = false;
  int threads = 1;
};

void BenchSimCommand(const BenchOptions& o) {
  const std::filesystem::path file =
      o.scenario.empty() ? sim::DataDirectory() / "scenarios" / "campus_loop.yaml" : std::filesystem::path(o.scenario);
  sim::SimBenchParams params;
  params.duration_s = o.duration_s.value_or(60.0);
  params.laser_threads = o.threads;
  params.ValidateOrThrow();  // before loading the world
  const sim::SimBenchResult r = sim::RunSimBench(sim::LoadScenario(file), params);
  const sim::Scenario& s = r.scenario;
  const sim::RunStats& st = r.stats;
  const double wall = st.wall_time_s > 0 ? st.wall_time_s : 1.0;
  if (o.json) {
    nlohmann::json j = StatsJson(st);
    j["scenario"] = s.name;
    j["laser_threads"] = o.threads;
    j["time_split_fraction"] = {{"physics", st.physics_wall_s / wall},
                                {"laser", st.laser_wall_s / wall},
                                {"other", (st.other_wall_s() + st.localizer_wall_s) / wall}};
    AddMachineLoadJson(j, r.load);
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("bench sim: %s, %.1f s simulated (physics %.0f Hz, laser %.0f Hz x %d beams, IMU %.0f Hz, odometry %.0f Hz, no camera), laser threads %d\n",
              s.name.c_str(), st.sim_time_s, s.physics_hz, s.robot.laser.rate_hz, s.robot.laser.beams,
              s.robot.imu.rate_hz, s.robot.odometry.rate_hz, o.threads);
  std::printf("real_time_factor: %.1f (%.3f s wall; setup %.3f s not counted: world build, physics settling)\n",
              st.real_time_factor(), st.wall_time_s, st.setup_wall_s);
  std::printf("laser_rays_per_s: %.0f (%lld rays)\n", st.laser_rays_per_s(), static_cast<long long>(st.rays));
  std::printf("time split: physics %.1f%% (%.3f s), laser %.1f%% (%.3f s), other %.1f%% (%.3f s)\n",
              100.0 * st.physics_wall_s / wall, st.physics_wall_s, 100.0 * st.laser_wall_s / wall, st.laser_wall_s,
              100.0 * (st.other_wall_s() + st.localizer_wall_s) / wall, st.other_wall_s() + st.localizer_wall_s);
  std::printf("route progress: %.1f m, obstacle contact steps: %lld\n", st.route_progress_m,
              static_cast<long long>(st.obstacle_contact_steps));
  std::printf("%s\n", MachineLoadLine(r.load).c_str());
}

}  // namespace

void RegisterRunCommands(CLI::App& app, CLI::App& bench, CliContext& ctx) {
  auto run = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario headless as fast as possible and record it");
  cmd->add_option("scenario", run->scenario, "Scenario YAML file")->required();
  cmd->add_option("--out", run->out_dir, "Output folder")->required();
  cmd->add_option("--seed", run->seed, "Override the scenario seed");
  cmd->add_option("--duration", run->duration_s, "Override duration_s [s]");
  cmd->add_option("--junit", run->junit, "Write a JUnit XML report of the expectations");
  cmd->add_option("--threads", run->threads, "OpenMP threads for the laser beams (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--set", run->set,
                  "Change a scenario key before parsing, KEY.PATH=YAML (e.g. localizer.particles=5000); repeatable; "
                  "checked as strictly as the file (an unknown key is an error naming it)");
  cmd->add_flag("--quiet", run->quiet, "No progress or summary output");
  cmd->add_flag("--force", run->force,
                "Clear a used --out folder first (without it, a folder holding anything but logs is refused)");
  cmd->callback([run, &ctx] { RunCommand(*run, ctx); });

  auto b = std::make_shared<BenchOptions>();
  CLI::App* bs = bench.add_subcommand("sim", "Closed-loop simulation speed on the campus loop");
  bs->add_option("--scenario", b->scenario, "Scenario file (default scenarios/campus_loop.yaml)");
  bs->add_option("--duration", b->duration_s, "Simulated seconds (default 60)");
  bs->add_option("--threads", b->threads, "OpenMP threads for the laser beams")->check(CLI::Range(1, 256));
  bs->add_flag("--json", b->json, "Machine-readable output");
  bs->callback([b] { BenchSimCommand(*b); });
}

}  // namespace simloc::cli
