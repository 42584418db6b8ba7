// simloc render commands: `render` (one camera picture of a world), `world overview` (top-down orthographic
// picture), `world export` (the render meshes as PLY), `dataset` (camera images along a scenario run) and
// `bench render` (frames per second of the off-screen renderer).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <thread>
#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "render/renderer.h"
#include "sim/sensors/camera_sensor.h"
#include "sim/bench/machine_load.h"
#include "sim/bench/render_bench.h"
#include "sim/cli/bench_report.h"
#include "sim/cli/commands.h"
#include "sim/common/data_paths.h"
#include "sim/recording/dataset_writer.h"
#include "sim/recording/output_folder.h"
#include "sim/recording/recorder.h"
#include "sim/scene/render_scene.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_runner.h"
#include "sim/world/world_loader.h"

namespace simloc::cli {
namespace {

using sim::WorldDescription;

WorldDescription LoadWorldArgument(const std::string& value) {
  return sim::LoadWorld(sim::ResolveDataFile(value, "worlds", std::filesystem::current_path()));
}

// "x,y,z,roll_deg,pitch_deg,yaw_deg" -> the camera body pose (REP-103: x forward, y left, z up).
Isometry3 ParsePose(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("<command line>", 0, "--pose", "'" + item + "' is not a number");
    }
  }
  if (v.size() != 6) {
    throw InputError("<command line>", 0, "--pose", "expected x,y,z,roll_deg,pitch_deg,yaw_deg (6 numbers)");
  }
  for (double x : v) {
    if (!std::isfinite(x)) throw InputError("<command line>", 0, "--pose", "values must be finite");
  }
  return MakePose(v[0], v[1], v[2], DegToRad(v[3]), DegToRad(v[4]), DegToRad(v[5]));
}

void CheckPoseInsideWorld(const WorldDescription& world, const Isometry3& T_world_body) {
  const Eigen::AlignedBox3d box = world.Bounds();
  const Eigen::Vector3d p = T_world_body.translation();
  const std::string file = world.source.empty() ? world.name : world.source.string();
  if (box.isEmpty() || p.x() < box.min().x() || p.x() > box.max().x() || p.y() < box.min().y() ||
      p.y() > box.max().y()) {
    std::ostringstream msg;
    msg << "position (" << p.x() << ", " << p.y() << ") is outside the world (x " << box.min().x() << ".."
        << box.max().x() << ", y " << box.min().y() << ".." << box.max().y() << ")";
    throw InputError(file, 0, "--pose", msg.str());
  }
  if (world.terrain.cols >= 2 && p.z() < world.terrain.HeightAt(p.x(), p.y())) {
    throw InputError(file, 0, "--pose", "the camera is below the terrain (ground height there is " +
                                            std::to_string(world.terrain.HeightAt(p.x(), p.y())) + " m)");
  }
}

// meta.yaml's sensors block: rates, frames and the extrinsics T_base_<sensor> (xyz [m] + quaternion xyzw).
std::string PoseYaml(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  char buf[256];
  std::snprintf(buf, sizeof(buf), "{xyz: [%.6f, %.6f, %.6f], qxyzw: [%.9f, %.9f, %.9f, %.9f]}", T.translation().x(),
                T.translation().y(), T.translation().z(), q.x(), q.y(), q.z(), q.w());
  return buf;
}

std::string DatasetSensorsYaml(const sim::Scenario& scenario) {
  const sim::RobotDescription& r = scenario.robot;
  std::ostringstream y;
  y << "  frames: {world: \"ENU (REP-103)\", base: \"chassis footprint centre on the wheel-contact plane\", "
       "camera: \"optical: z forward, x right, y down\"}\n";
  y << "  versions: {simloc: \"" << SIMLOC_VERSION << "\"}\n";
  y << "  laser: {rate_hz: " << r.laser.rate_hz << ", beams: " << r.laser.beams << ", fov_deg: "
    << r.laser.fov_rad * 180.0 / std::numbers::pi << ", max_range_m: " << r.laser.max_range_m
    << ", range_noise_m: " << r.laser.range_noise_m << ", file: scans.bin, sweeps: laser/sweeps, "
    << "T_base_pantilt: " << PoseYaml(r.pan_tilt.T_base_pantilt) << ", T_pantilt_laser: "
    << PoseYaml(r.pan_tilt.T_pantilt_laser) << "}\n";
  y << "  imu: {rate_hz: " << r.imu.rate_hz << ", file: imu.csv, T_base_imu: " << PoseYaml(Eigen::Isometry3d::Identity())
    << "}\n";
  y << "  odometry: {rate_hz: " << r.odometry.rate_hz << ", file: odometry.tum}\n";
  y << "  groundtruth: {rate_hz: 50, file: groundtruth.tum}\n";
  y << "  camera: {rate_hz: " << r.camera.rate_hz << ", width: " << r.camera.width_px << ", height: "
    << r.camera.height_px << ", on_pan_tilt: " << (r.camera.on_pan_tilt ? "true" : "false")
    << ", T_base_camera: " << PoseYaml(r.camera.T_base_camera) << "}\n";
  return y.str();
}

std::unique_ptr<render::Renderer> MakeWorldRenderer(const WorldDescription& world, int width, int height,
                                                    const render::Lighting& lighting) {
  auto renderer = render::MakeOsmesaRenderer({width, height, 2, 4096});
  renderer->SetScene(sim::BuildRenderScene(world));
  renderer->SetLighting(lighting);
  return renderer;
}

render::Lighting PickLighting(const WorldDescription& world, const std::string& light, bool shadows) {
  render::Lighting l = light == "bad" ? sim::BadRenderLighting(world.lighting) : sim::RenderLightingFromWorld(world.lighting);
  l.shadows = shadows;
  return l;
}

struct RenderOptions {
  std::string world;
  std::string pose;
  std::string out;
  std::string depth;
  int width = 720;
  int height = 576;
  double hfov_deg = 60.0;
  std::string light = "normal";
  bool no_shadows = false;
  double time_s = 0.0;  // walking people where they are at this sim time
};

void RunRender(const RenderOptions& o) {
  const WorldDescription world = LoadWorldArgument(o.world);
  const Isometry3 T_world_body = ParsePose(o.pose);
  CheckPoseInsideWorld(world, T_world_body);
  if (!(o.hfov_deg > 0.0 && o.hfov_deg < 170.0)) {
    throw InputError("<command line>", 0, "--hfov", "must be between 0 and 170 degrees");
  }
  sim::CameraParams cp;
  cp.width_px = o.width;
  cp.height_px = o.height;
  cp.hfov_rad = DegToRad(o.hfov_deg);
  const CameraIntrinsics k = sim::CameraIntrinsicsFromParams(cp, "<command line>");
  auto renderer = MakeWorldRenderer(world, o.width, o.height, PickLighting(world, o.light, !o.no_shadows));
  if (!(o.time_s >= 0 && o.time_s <= sim::kMaxScenarioDurationS)) {
    throw InputError("<command line>", 0, "--time", "must be in [0, 1e6] s");
  }
  if (!world.people.empty()) renderer->SetNodePoses(sim::PeopleNodePoses(world, o.time_s));  // walking people
  const render::RenderOutput out =
      renderer->Render(sim::CameraModelFromIntrinsics(k), T_world_body * sim::T_body_optical());
  sim::WriteRgbPng(o.out, out.width_px, out.height_px, out.rgb);
  if (!o.depth.empty()) sim::WriteDepthPng(o.depth, out.width_px, out.height_px, out.depth_m);
  std::cout << "wrote " << o.out << (o.depth.empty() ? "" : " and " + o.depth) << " (" << o.width << "x"
            << o.height << ", fx " << k.fx_px << " px)\n";
}

// cut_above_m: when set, everything higher than this world z is left out (a ceiling, roofs), by putting the
// near plane there.
void RunOverview(const std::string& world_arg, const std::string& out_file, int size_px, const std::string& light,
                 std::optional<double> cut_above_m) {
  const WorldDescription world = LoadWorldArgument(world_arg);
  const Eigen::AlignedBox3d box = world.Bounds();
  if (box.isEmpty()) throw InputError(world.source.string(), 0, "world", "the world is empty");
  const Eigen::Vector3d extent = box.sizes().cwiseMax(1e-3);
  const double px_per_m = size_px / std::max(extent.x(), extent.y());
  render::CameraModel cam;
  cam.projection = render::CameraModel::Projection::kOrthographic;
  cam.width_px = std::max(1, static_cast<int>(std::ceil(extent.x() * px_per_m)));
  cam.height_px = std::max(1, static_cast<int>(std::ceil(extent.y() * px_per_m)));
  cam.fx_px = cam.fy_px = px_per_m;
  cam.cx_px = 0.5 * (cam.width_px - 1);
  cam.cy_px = 0.5 * (cam.height_px - 1);
  const double top = cut_above_m ? *cut_above_m + 1.0 : box.max().z() + 10.0;
  cam.near_m = 1.0;
  cam.far_m = top - box.min().z() + 10.0;
  // Looking straight down: image right = world +x, image down = world -y (north up).
  Isometry3 T_world_camera = Isometry3::Identity();
  T_world_camera.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  T_world_camera.translation() = Eigen::Vector3d(box.center().x(), box.center().y(), top);
  auto renderer = MakeWorldRenderer(world, cam.width_px, cam.height_px, PickLighting(world, light, true));
  const render::RenderOutput out = renderer->Render(cam, T_world_camera, {true, false});
  sim::WriteRgbPng(out_file, out.width_px, out.height_px, out.rgb);
  std::cout << "wrote " << out_file << " (" << cam.width_px << "x" << cam.height_px << ", " << 1.0 / px_per_m
            << " m per pixel)\n";
}

void RunExport(const std::string& world_arg, const std::string& out_file) {
  const WorldDescription world = LoadWorldArgument(world_arg);
  const render::Scene scene = sim::BuildRenderScene(world);
  sim::ExportScenePly(scene, out_file);
  std::size_t faces = 0;
  for (const auto& m : scene.meshes) faces += m.indices.size() / 3;
  std::cout << "wrote " << out_file << " (" << faces << " triangles)\n";
}

struct DatasetOptions {
  std::string scenario;
  std::string out;
  double rate_hz = 0.0;
  double duration_s = 0.0;
  int width = 0;
  int height = 0;
  bool force = false;  // clear a used --out folder (sim/recording/output_folder.h)
};

void RunDataset(const DatasetOptions& o) {
  sim::Scenario scenario = sim::LoadScenario(o.scenario);
  if (o.duration_s > 0) scenario.duration_s = o.duration_s;
  sim::CameraParams cp = scenario.robot.camera;
  if (!cp.enabled) {
    throw InputError(scenario.robot.source.empty() ? scenario.source.string() : scenario.robot.source, 0,
                     "camera.enabled", "the robot's camera is disabled; enable it (or override it in sensors:)");
  }
  if (o.width > 0) cp.width_px = o.width;
  if (o.height > 0) cp.height_px = o.height;
  cp.rate_hz = o.rate_hz > 0 ? o.rate_hz : (cp.rate_hz > 0 ? cp.rate_hz : 2.0);
  const double rate = cp.rate_hz;
  if (!(rate > 0) || rate > scenario.physics_hz) {
    throw InputError("<command line>", 0, "--rate", "camera rate must be in (0, physics_hz]");
  }
  scenario.robot.camera = cp;
  const sim::OutputFolder folder = sim::OutputFolder::Prepare(o.out, o.force, "simloc dataset " + o.scenario);
  // The runner's own camera renders on its exact tick schedule; the sink only writes.
  sim::ScenarioRunner runner(scenario, nullptr, sim::RunnerParams{});
  sim::DatasetInfo info;
  info.scenario = scenario.source.string();
  info.world = scenario.world_file.string();
  info.seed = scenario.seed;
  info.rate_hz = rate;
  info.sensors_yaml = DatasetSensorsYaml(scenario);
  // The run's own streams (ground truth, odometry, IMU, scans, all points) go into the same folder.
  sim::RecorderOptions rec_options;
  rec_options.scans = true;
  rec_options.points_ply = scenario.outputs.points_ply;
  sim::Recorder recorder(o.out, rec_options);
  sim::SweepPlySink sweeps(o.out);
  sim::DatasetWriter writer(o.out, info);
  sim::CameraDatasetSink sink(writer);
  runner.AddSink(&sink);
  runner.AddSink(&recorder);
  runner.AddSink(&sweeps);
  const auto t0 = std::chrono::steady_clock::now();
  // A progress bar only when a person watches (stderr is a terminal): frames written, their rate, and the time
  // left if the run goes to duration_s (a route that finishes early ends sooner).
  const bool show_progress = isatty(STDERR_FILENO) != 0;
  const double duration_s = scenario.duration_s;
  const sim::RunStats& stats = runner.Run([&](const sim::RunStats& s) {
    if (!show_progress) return;
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double done = duration_s > 0 ? std::clamp(s.sim_time_s / duration_s, 0.0, 1.0) : 0.0;
    constexpr int kBarWidth = 30;
    const int filled = static_cast<int>(done * kBarWidth);
    const std::string bar = std::string(filled, '#') + std::string(kBarWidth - filled, '.');
    const double eta_s = done > 0 ? wall_s * (1.0 - done) / done : 0.0;
    std::fprintf(stderr, "\r[simloc dataset] [%s] %3.0f%%  %zu frames  %.1f frames/s  ETA %.0f s   ", bar.c_str(),
                 100.0 * done, static_cast<std::size_t>(writer.count()),
                 wall_s > 0 ? static_cast<double>(writer.count()) / wall_s : 0.0, eta_s);
    std::fflush(stderr);
  });
  if (show_progress) std::fputc('\n', stderr);
  recorder.Close();
  sweeps.Finish();
  writer.SetSweeps(sweeps.sweeps());
  writer.Finish();
  folder.MarkComplete();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "wrote " << writer.count() << " images (" << cp.width_px << "x" << cp.height_px << " at " << rate
            << " Hz over " << stats.sim_time_s << " s simulated, " << wall << " s wall) to " << o.out << "\n";
}

// `bench render --baseline NAME`: the old path a change is measured against, in the same run.
render::RendererParams BaselineRendererParams(const std::string& name) {
  render::RendererParams p;
  if (name == "per-pixel-sun") {
    p.bake_sun_light = false;
  } else if (name == "per-pixel") {
    p.bake_lamp_light = false;
  } else if (name == "no-split") {
    p.split_cell_m = 0.0;
  } else if (name.rfind("flush-", 0) == 0 && name.size() > 6 &&
             name.find_first_not_of("0123456789", 6) == std::string::npos && name.size() < 16) {
    p.flush_triangles = std::stoi(name.substr(6));  // not an older path: the flushing option, to compare
  } else {
    throw InputError("<command line>", 0, "--baseline", "unknown baseline '" + name + "'");
  }
  return p;
}

void RunBench(bool json, int frames, const std::string& only_world, const std::string& baseline) {
  struct Case {
    std::string world;
    sim::RenderBenchResult r;
  };
  std::vector<Case> results;
  if (!baseline.empty()) BaselineRendererParams(baseline);  // a bad name is an input error before any work
  const sim::MachineLoadMeter meter;
  for (const auto& [world_name, path] : {std::pair<std::string, std::string>{"campus", "main_loop"}, {"office", "office_tour"}}) {
    if (!only_world.empty() && only_world != world_name) continue;
    const WorldDescription world = LoadWorldArgument(world_name);
    for (const auto& [w, h] : {std::pair<int, int>{720, 576}, {640, 480}}) {
      sim::RenderBenchParams params;
      params.path = path;
      params.width_px = w;
      params.height_px = h;
      params.frames = frames;
      if (!baseline.empty()) {
        params.compare = true;
        params.baseline = BaselineRendererParams(baseline);
      }
      results.push_back({world_name, sim::RunRenderBench(world, params)});
    }
  }
  const sim::MachineLoad load = meter.Finish();
  std::string description;
  {
    auto r = render::MakeOsmesaRenderer({16, 16, 2, 0});
    description = r->Description();
  }
  const char* threads_env = std::getenv("LP_NUM_THREADS");
  const std::string threads = threads_env ? threads_env : "2";
  if (json) {
    nlohmann::json j;
    j["benchmark"] = "render";
    j["renderer"] = description;
    j["llvmpipe_threads"] = threads;
    j["readback"] = "rgb8 + float depth";
    j["target_fps_720x576"] = 30;
    AddMachineLoadJson(j, load);  // other processes on the machine lower the wall-clock fps
    j["cores"] = std::thread::hardware_concurrency();
    for (const Case& c : results) {
      const sim::RenderBenchResult& r = c.r;
      j["results"].push_back({{"world", c.world}, {"width", r.width_px}, {"height", r.height_px}, {"frames", r.frames},
                              {"fps", r.fps}, {"ms_per_frame", r.ms_per_frame}, {"cpu_ms_per_frame", r.cpu_ms_per_frame},
                              {"main_thread_cpu_ms_per_frame", r.main_cpu_ms_per_frame}, {"triangles", r.triangles},
                              {"scene_build_upload_s", r.upload_s}, {"first_frame_with_shadow_map_s", r.first_frame_s}});
      if (!baseline.empty()) {
        j["results"].back()["baseline"] = {{"name", baseline}, {"fps", r.baseline_fps}, {"ms_per_frame", r.baseline_ms_per_frame},
                                           {"cpu_ms_per_frame", r.baseline_cpu_ms_per_frame},
                                           {"main_thread_cpu_ms_per_frame", r.baseline_main_cpu_ms_per_frame},
                                           {"cpu_ratio", r.cpu_ms_per_frame / r.baseline_cpu_ms_per_frame}};
      }
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "renderer: " << description << ", " << threads << " llvmpipe threads; colour + depth read back; "
              << std::thread::hardware_concurrency() << " cores\n";
    for (const Case& c : results) {
      const sim::RenderBenchResult& r = c.r;
      std::printf("%-8s %4dx%-4d %7zu triangles  %6.1f fps  %6.2f ms/frame  %6.2f CPU ms/frame (%.2f main thread)  (scene build+upload %.2f s, first frame %.2f s)\n",
                  c.world.c_str(), r.width_px, r.height_px, r.triangles, r.fps, r.ms_per_frame, r.cpu_ms_per_frame,
                  r.main_cpu_ms_per_frame, r.upload_s, r.first_frame_s);
      if (!baseline.empty()) {
        std::printf("  baseline %-13s %6.1f fps  %6.2f ms/frame  %6.2f CPU ms/frame (%.2f main thread)  (new / baseline CPU: x%.3f, wall: x%.3f)\n",
                    baseline.c_str(), r.baseline_fps, r.baseline_ms_per_frame, r.baseline_cpu_ms_per_frame,
                    r.baseline_main_cpu_ms_per_frame,
                    r.cpu_ms_per_frame / r.baseline_cpu_ms_per_frame, r.ms_per_frame / r.baseline_ms_per_frame);
      }
    }
    std::printf("%s\n", MachineLoadLine(load).c_str());
  }
}

}  // namespace

void RegisterRenderCommands(CLI::App& app, CLI::App& bench, CliContext& ctx) {
  auto render_opts = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand(
      "render", "Render one camera image of a world. The pose is the camera BODY frame (REP-103: x forward, "
                "y left, z up; angles in degrees); the optical frame is derived from it.");
  render->add_option("world", render_opts->world, "World name or file")->required();
  render->add_option("--pose", render_opts->pose, "x,y,z,roll_deg,pitch_deg,yaw_deg of the camera body frame")->required();
  render->add_option("--out", render_opts->out, "Output PNG (RGB)")->required();
  render->add_option("--depth", render_opts->depth, "Output 16-bit PNG of z-depth in millimetres");
  render->add_option("--width", render_opts->width, "Image width in pixels")->check(CLI::Range(2, 8192));
  render->add_option("--height", render_opts->height, "Image height in pixels")->check(CLI::Range(2, 8192));
  render->add_option("--hfov", render_opts->hfov_deg, "Horizontal field of view in degrees");
  render->add_option("--light", render_opts->light, "normal | bad (low, dim, strongly directional)")
      ->check(CLI::IsMember({"normal", "bad"}));
  render->add_flag("--no-shadows", render_opts->no_shadows, "Disable sun shadows");
  render->add_option("--time", render_opts->time_s, "Sim time [s] at which the world's walking people are shown (default 0)");
  render->callback([render_opts, &ctx] {
    RunRender(*render_opts);
    ctx.exit_code = 0;
  });

  CLI::App* world = app.add_subcommand("world", "World tools: overview picture, mesh export");
  world->require_subcommand(1);
  auto ov_world = std::make_shared<std::string>();
  auto ov_out = std::make_shared<std::string>();
  auto ov_size = std::make_shared<int>(1200);
  auto ov_light = std::make_shared<std::string>("normal");
  CLI::App* overview = world->add_subcommand("overview", "Top-down orthographic picture of the whole world (north up)");
  overview->add_option("world", *ov_world, "World name or file")->required();
  overview->add_option("--out", *ov_out, "Output PNG")->required();
  overview->add_option("--size", *ov_size, "Pixels along the longer side")->check(CLI::Range(16, 8192));
  overview->add_option("--light", *ov_light, "normal | bad")->check(CLI::IsMember({"normal", "bad"}));
  auto ov_cut = std::make_shared<double>(0.0);
  CLI::Option* cut = overview->add_option("--cut-above", *ov_cut, "Leave out everything above this height [m] (a ceiling)");
  overview->callback([=, &ctx] {
    RunOverview(*ov_world, *ov_out, *ov_size, *ov_light, cut->count() > 0 ? std::optional<double>(*ov_cut) : std::nullopt);
    ctx.exit_code = 0;
  });
  auto ex_world = std::make_shared<std::string>();
  auto ex_out = std::make_shared<std::string>();
  CLI::App* exporter = world->add_subcommand("export", "All render triangles in the world frame as binary PLY with colours");
  exporter->add_option("world", *ex_world, "World name or file")->required();
  exporter->add_option("--out", *ex_out, "Output .ply")->required();
  exporter->callback([=, &ctx] {
    RunExport(*ex_world, *ex_out);
    ctx.exit_code = 0;
  });

  auto ds = std::make_shared<DatasetOptions>();
  CLI::App* dataset = app.add_subcommand("dataset", "Run a scenario and write the camera's images, depth and poses");
  dataset->add_option("scenario", ds->scenario, "Scenario file")->required();
  dataset->add_option("--out", ds->out, "Output folder")->required();
  dataset->add_option("--rate", ds->rate_hz, "Images per second (default: the camera's rate_hz, else 2)");
  dataset->add_option("--duration", ds->duration_s, "Override the scenario duration (s)");
  dataset->add_option("--width", ds->width, "Override the image width")->check(CLI::Range(2, 8192));
  dataset->add_option("--height", ds->height, "Override the image height")->check(CLI::Range(2, 8192));
  dataset->add_flag("--force", ds->force, "Clear a used --out folder first (without it, it is refused)");
  dataset->callback([ds, &ctx] {
    RunDataset(*ds);
    ctx.exit_code = 0;
  });

  auto bench_json = std::make_shared<bool>(false);
  auto bench_frames = std::make_shared<int>(60);
  auto bench_world = std::make_shared<std::string>();
  CLI::App* bench_render = bench.add_subcommand("render", "Off-screen rendering fps (campus and office views)");
  bench_render->add_flag("--json", *bench_json, "Machine-readable output");
  bench_render->add_option("--frames", *bench_frames, "Timed frames per case")->check(CLI::Range(1, 10000));
  bench_render->add_option("--world", *bench_world, "Only this world (campus or office)")
      ->check(CLI::IsMember({"campus", "office"}));
  auto bench_baseline = std::make_shared<std::string>();
  bench_render->add_option("--baseline", *bench_baseline,
                           "Also time this older path, frame by frame alternately in the same run (per-pixel-sun: "
                           "the shadow map looked up per pixel; per-pixel: no lightmap at all; no-split: one draw per mesh; "
                           "flush-N: the default "
                           "path with RendererParams::flush_triangles = N, to measure that option)");
  bench_render->callback([=, &ctx] {
    RunBench(*bench_json, *bench_frames, *bench_world, *bench_baseline);
    ctx.exit_code = 0;
  });
}

}  // namespace simloc::cli
