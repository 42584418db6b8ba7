// simloc map build | info | render: building localizer maps from worlds, inspecting and previewing map files;
// simloc bench raycast: map ray-casting speed on 181-beam fans from ground poses;
// simloc bench map-agreement: how well map ray casts agree with the simulator's exact laser. The benchmark
// engines are in sim/bench/ (raycast_bench.h, map_agreement_bench.h); this file parses, calls and prints.
#include <omp.h>

#include <cstdlib>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "localizer/map/elevation_map.h"
#include "localizer/common/input_error.h"
#include "localizer/map/map_io.h"
#include "localizer/map/mls_map.h"
#include "localizer/common/pose.h"
#include "sim/bench/map_agreement_bench.h"
#include "sim/bench/ray_fans.h"
#include "sim/bench/raycast_bench.h"
#include "sim/cli/bench_report.h"
#include "sim/cli/commands.h"
#include "sim/common/data_paths.h"
#include "sim/common/ply.h"
#include "sim/evaluation/scan_map.h"
#include "sim/scenario/localizer_config.h"
#include "sim/mapping/map_builder.h"
#include "sim/mapping/map_cache.h"
#include "sim/scenario/scenario.h"
#include "sim/world/world_loader.h"

namespace simloc::cli {
namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

[[noreturn]] void BadOption(const std::string& option, const std::string& reason) {
  throw InputError("<command line>", 0, option, reason);
}

double CheckedCell(const std::optional<double>& cell, double fallback) {
  if (!cell) return fallback;
  if (!std::isfinite(*cell) || !(*cell > 0)) {
    std::ostringstream s;
    s << "cell size must be > 0 m, got " << *cell;
    BadOption("--cell", s.str());
  }
  if (*cell < 0.01) BadOption("--cell", "cell size below 0.01 m is not supported");
  return *cell;
}

std::filesystem::path ResolveWorld(const std::string& value) {
  return sim::ResolveDataFile(value, "worlds", std::filesystem::current_path());
}

std::string Mb(std::size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f MB", bytes / 1e6);
  return buf;
}

// --- the map's facts, for info and build ---------------------------------------------------------------------
nlohmann::json MapJson(const Map& map) {
  nlohmann::json j;
  j["kind"] = map.Kind();
  const MapBounds b = map.Bounds();
  j["bounds_m"] = {b.min_x_m, b.min_y_m, b.max_x_m, b.max_y_m};
  j["memory_bytes"] = MapMemoryBytes(map);
  if (const auto* mls = dynamic_cast<const MlsMap*>(&map)) {
    const MapGrid& g = mls->grid();
    j["cell_m"] = g.cell_m;
    j["cols"] = g.cols;
    j["rows"] = g.rows;
    j["cells"] = g.NumCells();
    j["occupied_cells"] = mls->OccupiedCells();
    j["multi_level_cells"] = mls->MultiLevelCells();
    j["patches"] = mls->NumPatches();
    j["gap_threshold_m"] = mls->params().gap_threshold_m;
    j["clearance_m"] = mls->params().clearance_m;
    j["max_ground_depth_m"] = mls->params().max_ground_depth_m;
  } else if (const auto* el = dynamic_cast<const ElevationMap*>(&map)) {
    const MapGrid& g = el->grid();
    j["cell_m"] = g.cell_m;
    j["cols"] = g.cols;
    j["rows"] = g.rows;
    j["cells"] = g.NumCells();
    j["known_cells"] = el->KnownCells();
  }
  return j;
}

void PrintMap(const nlohmann::json& j) {
  std::printf("kind:        %s\n", j["kind"].get<std::string>().c_str());
  std::printf("grid:        %d x %d cells of %.3f m (%zu cells)\n", j["cols"].get<int>(), j["rows"].get<int>(),
              j["cell_m"].get<double>(), j["cells"].get<std::size_t>());
  const auto& b = j["bounds_m"];
  std::printf("bounds:      x %.2f .. %.2f m, y %.2f .. %.2f m\n", b[0].get<double>(), b[2].get<double>(),
              b[1].get<double>(), b[3].get<double>());
  if (j.contains("patches")) {
    std::printf("patches:     %zu in %zu occupied cells, %zu cells with several levels\n",
                j["patches"].get<std::size_t>(), j["occupied_cells"].get<std::size_t>(),
                j["multi_level_cells"].get<std::size_t>());
    std::printf("levels:      gap threshold %.2f m, clearance %.2f m, max ground depth %.2f m\n",
                j["gap_threshold_m"].get<double>(), j["clearance_m"].get<double>(),
                j["max_ground_depth_m"].get<double>());
  } else {
    std::printf("known cells: %zu\n", j["known_cells"].get<std::size_t>());
  }
  std::printf("memory:      %s\n", Mb(j["memory_bytes"].get<std::size_t>()).c_str());
}

// --- map build ----------------------------------------------------------------------------------------------
struct BuildOptions {
  std::string world;
  std::string kind;
  std::string source;
  std::string scenario;
  std::string points;
  std::optional<double> cell_m;
  uint64_t seed = 0;
  bool exact = false;
  int samples = 0;
  int threads = 0;
  std::string out;
  std::string png;
  bool json = false;
};

void BuildCommand(const BuildOptions& o) {
  const double cell_m = CheckedCell(o.cell_m, o.kind == "elevation" ? 0.25 : 0.1);
  if (o.kind == "mls" && o.source == "aerial")
    BadOption("--source", "an aerial survey sees only the highest surface: use --kind elevation");
  if (o.kind == "elevation" && o.source == "scans") BadOption("--source", "scans build MLS maps: use --kind mls");
  if (o.source == "scans" && o.scenario.empty() && o.points.empty())
    BadOption("--source", "scans need --scenario S (its mapping run) or --points FILE.ply");
  if (o.samples < 0 || o.samples > 16) BadOption("--samples", "must be in 1..16");
  const std::filesystem::path world_file = ResolveWorld(o.world);
  const sim::WorldDescription world = sim::LoadWorld(world_file);
  const sim::WorldRaycaster caster(world);

  const auto t0 = Clock::now();
  std::unique_ptr<Map> map;
  nlohmann::json extra;
  if (o.source == "geometry" && o.kind == "mls") {
    sim::GeometryMlsParams params;
    params.cell_m = cell_m;
    if (o.samples) params.samples_per_axis = std::max(2, o.samples);
    map = std::make_unique<MlsMap>(sim::BuildMlsFromGeometry(caster, params, o.threads));
  } else if (o.kind == "elevation") {
    sim::AerialSurveyParams params =
        (o.source == "geometry" || o.exact) ? sim::AerialSurveyParams::Exact() : sim::AerialSurveyParams{};
    params.cell_m = cell_m;
    params.seed = o.seed;
    if (o.samples) params.samples_per_axis = o.samples;
    extra["aerial"] = {{"height_noise_sigma_m", params.height_noise_sigma_m},
                       {"edge_smoothing_sigma_m", params.edge_smoothing_sigma_m},
                       {"offset_m", {params.offset_x_m, params.offset_y_m}},
                       {"miss_thin_probability", params.miss_thin_probability},
                       {"seed", params.seed}};
    map = std::make_unique<ElevationMap>(sim::BuildAerialElevationMap(caster, params, o.threads));
  } else {  // mls from scans
    std::vector<Eigen::Vector3f> points;
    if (!o.points.empty()) {
      points = sim::ReadPlyPoints(o.points);
      extra["points_file"] = o.points;
    } else {
      sim::Scenario scenario =
          sim::LoadScenario(sim::ResolveDataFile(o.scenario, "scenarios", std::filesystem::current_path()));
      if (o.seed) scenario.seed = o.seed;
      sim::MappingRunPoints run = sim::CollectMappingRunPoints(scenario);
      points = std::move(run.points_world);
      extra["mapping_run"] = {{"scenario", o.scenario}, {"scans", run.scans}, {"sim_time_s", run.sim_time_s}};
    }
    extra["points"] = points.size();
    map = std::make_unique<MlsMap>(sim::BuildScanMls(world, points, cell_m));
  }
  const double build_s = SecondsSince(t0);
  SaveMap(*map, o.out);
  if (!o.png.empty()) WriteMapPreviewPng(*map, o.png);

  nlohmann::json j = MapJson(*map);
  j["world"] = world_file.string();
  j["source"] = o.source;
  j["build_time_s"] = build_s;
  j["threads"] = o.threads > 0 ? o.threads : omp_get_max_threads();
  j["file"] = o.out;
  j["file_bytes"] = std::filesystem::file_size(o.out);
  if (extra.is_object()) j.update(extra);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("world:       %s\n", world_file.string().c_str());
  std::printf("source:      %s\n", o.source.c_str());
  PrintMap(j);
  std::printf("build time:  %.2f s (%d threads)\n", build_s, j["threads"].get<int>());
  std::printf("written:     %s (%s)\n", o.out.c_str(), Mb(j["file_bytes"].get<std::size_t>()).c_str());
}

// --- map info / render --------------------------------------------------------------------------------------
void InfoCommand(const std::string& file, bool json) {
  const auto t0 = Clock::now();
  const LoadedMap loaded = LoadMapWithInfo(file);
  const double load_s = SecondsSince(t0);
  nlohmann::json j = MapJson(*loaded.map);
  j["file"] = file;
  j["version"] = loaded.info.version;
  j["file_bytes"] = loaded.info.file_bytes;
  char crc[16];
  std::snprintf(crc, sizeof(crc), "%08x", loaded.info.crc32);
  j["crc32"] = crc;
  j["checksum_ok"] = true;  // a bad checksum throws before we get here
  j["load_time_s"] = load_s;
  if (json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("file:        %s (%s, format version %u)\n", file.c_str(), Mb(loaded.info.file_bytes).c_str(),
              loaded.info.version);
  PrintMap(j);
  std::printf("checksum:    ok (crc32 %s)\n", crc);
  std::printf("load time:   %.3f s\n", load_s);
}

void RenderCommand(const std::string& file, const std::string& out) {
  const auto map = LoadMap(file);
  WriteMapPreviewPng(*map, out);
  std::printf("wrote %s\n", out.c_str());
}

std::vector<Eigen::Isometry3d> ReadTumPoses(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, 0, "", "cannot open the pose file");
  std::vector<Eigen::Isometry3d> poses;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (!(s >> t >> x >> y >> z >> qx >> qy >> qz >> qw))
      throw InputError(file, line_no, "", "expected 't x y z qx qy qz qw'");
    const Eigen::Quaterniond q(qw, qx, qy, qz);
    if (!(std::abs(q.norm() - 1.0) < 1e-3)) throw InputError(file, line_no, "", "quaternion is not unit length");
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(x, y, z);
    poses.push_back(T);
  }
  if (poses.empty()) throw InputError(file, 0, "", "no poses in the file");
  return poses;
}

// --- bench raycast ----------------------------------------------------------------------------------------
struct RaycastOptions {
  std::string map;
  bool json = false;
  std::string poses;
  std::string dump;
  int threads = 0;
  int fans = 2000;
  uint64_t seed = 1;
  double min_seconds = 1.0;
  bool compare_walks = false;
  bool compare_packet = false;
  int jump_block_cells = 4;
  double jump_slab_m = 0.25;
};

// bench raycast --compare-walks: the same rays through the same MLS map with the empty-space jumps on
// (MlsMapParams::clearance_skip, with the given block and slab) and off (the pyramid walk alone, the default),
// alternating in one process so that the machine's load hits both alike; rays per CPU second, their ratio, and
// whether the ranges agree bit for bit.
nlohmann::json CompareMlsWalks(const MlsMap& loaded, const std::vector<Ray>& rays, const sim::RaycastBenchParams& params,
                               const std::vector<float>& ranges, int block_cells, double slab_m, bool print) {
  MlsMapParams on = loaded.params(), off = loaded.params();
  on.clearance_skip = true;
  on.clearance_block_cells = block_cells;
  on.clearance_slab_m = slab_m;
  off.clearance_skip = false;
  const MlsMap map(loaded.grid(), on, loaded.cell_offsets(), loaded.patches(), loaded.face_boxes());
  const MlsMap pyramid_only(loaded.grid(), off, loaded.cell_offsets(), loaded.patches(), loaded.face_boxes());
  nlohmann::json rounds = nlohmann::json::array();
  bool identical = true;
  std::vector<double> ratios;
  for (int round = 0; round < 2; ++round) {
    const sim::RaycastBenchResult now = sim::RunRaycastBench(map, rays, params);
    const sim::RaycastBenchResult before = sim::RunRaycastBench(pyramid_only, rays, params);
    identical = identical && before.ranges_m == ranges && now.ranges_m == ranges;
    for (std::size_t k = 0; k < now.runs.size(); ++k) {
      const double ratio = now.runs[k].rays_per_cpu_s / std::max(1.0, before.runs[k].rays_per_cpu_s);
      ratios.push_back(ratio);
      rounds.push_back({{"round", round}, {"threads", now.runs[k].threads},
                        {"pyramid_rays_per_cpu_s", before.runs[k].rays_per_cpu_s},
                        {"clearance_rays_per_cpu_s", now.runs[k].rays_per_cpu_s}, {"ratio", ratio}});
      if (print)
        std::printf("compare %d, threads %d: pyramid walk %.2f M rays per CPU second, with empty-space jumps %.2f M: "
                    "x%.2f\n",
                    round, now.runs[k].threads, before.runs[k].rays_per_cpu_s / 1e6, now.runs[k].rays_per_cpu_s / 1e6,
                    ratio);
    }
  }
  std::sort(ratios.begin(), ratios.end());
  const double median = ratios[ratios.size() / 2];
  if (print) std::printf("empty-space jumps: x%.2f rays per CPU second (median), ranges identical: %s\n", median,
                         identical ? "yes" : "NO");
  return {{"rounds", rounds}, {"median_ratio", median}, {"identical_ranges", identical}};
}

// bench raycast --compare-packet: the same rays through the same MLS map with the AVX-512 packet walk
// (MlsMapParams::packet_walk) and with the scalar pyramid walk, alternating in one process (three rounds), rays per
// CPU second, their ratio, and whether the ranges agree bit for bit.
nlohmann::json ComparePacketWalk(const MlsMap& loaded, const std::vector<Ray>& rays,
                                 const sim::RaycastBenchParams& params, bool print) {
  MlsMapParams on = loaded.params(), off = loaded.params();
  on.packet_walk = true;
  off.packet_walk = false;
  const MlsMap packet(loaded.grid(), on, loaded.cell_offsets(), loaded.patches(), loaded.face_boxes());
  const MlsMap scalar(loaded.grid(), off, loaded.cell_offsets(), loaded.patches(), loaded.face_boxes());
  nlohmann::json rounds = nlohmann::json::array();
  bool identical = true;
  std::vector<double> ratios;
  for (int round = 0; round < 3; ++round) {
    const sim::RaycastBenchResult before = sim::RunRaycastBench(scalar, rays, params);
    const sim::RaycastBenchResult now = sim::RunRaycastBench(packet, rays, params);
    identical = identical && before.ranges_m == now.ranges_m;
    for (std::size_t k = 0; k < now.runs.size(); ++k) {
      const double ratio = now.runs[k].rays_per_cpu_s / std::max(1.0, before.runs[k].rays_per_cpu_s);
      ratios.push_back(ratio);
      rounds.push_back({{"round", round}, {"threads", now.runs[k].threads},
                        {"scalar_rays_per_cpu_s", before.runs[k].rays_per_cpu_s},
                        {"packet_rays_per_cpu_s", now.runs[k].rays_per_cpu_s}, {"ratio", ratio}});
      if (print)
        std::printf("compare %d, threads %d: scalar walk %.2f M rays per CPU second, packet walk %.2f M: x%.2f\n", round,
                    now.runs[k].threads, before.runs[k].rays_per_cpu_s / 1e6, now.runs[k].rays_per_cpu_s / 1e6, ratio);
    }
  }
  std::sort(ratios.begin(), ratios.end());
  const double median = ratios[ratios.size() / 2];
  if (print)
    std::printf("packet walk: x%.2f rays per CPU second (median), ranges identical: %s%s\n", median,
                identical ? "yes" : "NO", packet.UsesPacketWalk() ? "" : " (no AVX-512 here: both walks are scalar)");
  return {{"rounds", rounds}, {"median_ratio", median}, {"identical_ranges", identical},
          {"packet_walk_available", packet.UsesPacketWalk()}};
}

void BenchRaycast(const RaycastOptions& o) {
  if (o.fans < 1) BadOption("--fans", "must be >= 1");
  if (o.threads < 0) BadOption("--threads", "must be >= 1");
  const auto t_load = Clock::now();
  const auto map = LoadMap(o.map);
  const double load_s = SecondsSince(t_load);
  const std::vector<Eigen::Isometry3d> poses =
      o.poses.empty() ? sim::RandomGroundPoses(*map, o.fans, o.seed) : ReadTumPoses(o.poses);
  std::vector<Ray> rays;
  rays.reserve(poses.size() * sim::kFanBeams);
  for (const auto& T : poses) sim::AppendFan(T, rays);

  sim::RaycastBenchParams params;
  if (o.threads > 0) params.thread_counts = {o.threads};
  params.max_range_m = sim::kFanRangeM;
  params.min_seconds = o.min_seconds;
  const sim::RaycastBenchResult r = sim::RunRaycastBench(*map, rays, params);
  nlohmann::json compare;
  if (o.compare_walks) {
    const auto* mls = dynamic_cast<const MlsMap*>(map.get());
    if (!mls) BadOption("--compare-walks", "needs an MLS map");
    if (o.jump_block_cells < 1) BadOption("--jump-block", "must be >= 1");
    if (!(o.jump_slab_m > 0)) BadOption("--jump-slab", "must be > 0");
    compare = CompareMlsWalks(*mls, rays, params, r.ranges_m, o.jump_block_cells, o.jump_slab_m, !o.json);
  }
  nlohmann::json compare_packet;
  if (o.compare_packet) {
    const auto* mls = dynamic_cast<const MlsMap*>(map.get());
    if (!mls) BadOption("--compare-packet", "needs an MLS map");
    compare_packet = ComparePacketWalk(*mls, rays, params, !o.json);
  }

  if (!o.dump.empty()) {
    std::ofstream out(o.dump);
    if (!out) BadOption("--dump", "cannot write " + o.dump);
    out << "# simloc bench raycast dump: one ray per line; range_m -1 = no hit within " << sim::kFanRangeM << " m\n";
    out << "ox_m,oy_m,oz_m,dx,dy,dz,range_m\n";
    char line[256];
    for (std::size_t k = 0; k < rays.size(); ++k) {
      const Ray& ray = rays[k];
      std::snprintf(line, sizeof(line), "%.6f,%.6f,%.6f,%.7f,%.7f,%.7f,%.6f\n", ray.origin_m.x(), ray.origin_m.y(),
                    ray.origin_m.z(), ray.direction.x(), ray.direction.y(), ray.direction.z(), r.ranges_m[k]);
      out << line;
    }
  }

  nlohmann::json runs = nlohmann::json::array();
  for (const sim::RaycastRun& run : r.runs)
    runs.push_back({{"threads", run.threads},
                    {"rays_per_s", run.rays_per_s},
                    {"rays_per_cpu_s", run.rays_per_cpu_s},
                    {"cpu_per_wall", run.cpu_per_wall},
                    {"passes", run.passes}});
  nlohmann::json j = {{"map", o.map},
                      {"kind", map->Kind()},
                      {"memory_bytes", MapMemoryBytes(*map)},
                      {"load_time_s", load_s},
                      {"poses", poses.size()},
                      {"rays", rays.size()},
                      {"beams_per_fan", sim::kFanBeams},
                      {"max_range_m", sim::kFanRangeM},
                      {"hit_fraction", double(r.hits) / rays.size()},
                      {"identical_across_threads", r.identical_across_threads},
                      {"runs", runs}};
  if (!compare.is_null()) j["compare_walks"] = compare;
  if (!compare_packet.is_null()) j["compare_packet"] = compare_packet;
  if (const auto* mls = dynamic_cast<const MlsMap*>(map.get())) j["packet_walk"] = mls->UsesPacketWalk();
  AddMachineLoadJson(j, r.load);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("map:        %s (%s, %s in memory, loaded in %.3f s)\n", o.map.c_str(), map->Kind().c_str(),
              Mb(MapMemoryBytes(*map)).c_str(), load_s);
  std::printf("rays:       %zu (%zu fans of %d beams, %.0f m, %s poses), %.1f%% hit\n", rays.size(), poses.size(),
              sim::kFanBeams, sim::kFanRangeM, o.poses.empty() ? "random ground" : "given", 100.0 * r.hits / rays.size());
  for (const sim::RaycastRun& run : r.runs)
    std::printf("threads %d:  %.2f M rays/s wall clock (%.2f M rays per CPU second, %.2f cores busy)\n", run.threads,
                run.rays_per_s / 1e6, run.rays_per_cpu_s / 1e6, run.cpu_per_wall);
  std::printf("%s\n", MachineLoadLine(r.load).c_str());
  std::printf("identical across thread counts: %s\n", r.identical_across_threads ? "yes" : "NO");
  if (const auto* mls = dynamic_cast<const MlsMap*>(map.get()))
    std::printf("walk:       %s\n", mls->UsesPacketWalk() ? "AVX-512 packet walk" : "scalar pyramid walk");
}

// --- bench map-agreement --------------------------------------------------------------------------------------
struct AgreementOptions {
  std::string world = "campus";
  bool json = false;
  int poses = 1000;
  uint64_t seed = 1;
  std::string cache;
  double mls_cell_m = 0.1;
  double elevation_cell_m = 0.25;
  std::vector<std::string> extra_maps;  // further map files to compare (e.g. an MLS map from scans)
};

void BenchMapAgreement(const AgreementOptions& o) {
  if (o.poses < 1) BadOption("--poses", "must be >= 1");
  CheckedCell(o.mls_cell_m, 0.1);
  CheckedCell(o.elevation_cell_m, 0.25);
  const std::filesystem::path world_file = ResolveWorld(o.world);
  const std::filesystem::path cache = o.cache.empty() ? sim::DefaultMapCacheDir() : std::filesystem::path(o.cache);
  const sim::WorldDescription world = sim::LoadWorld(world_file);

  struct Entry {
    std::string name, kind, source;
    double cell;
  };
  const std::vector<Entry> entries = {{"mls_geometry", "mls", "geometry", o.mls_cell_m},
                                      {"elevation_aerial", "elevation", "aerial", o.elevation_cell_m},
                                      {"elevation_exact", "elevation", "geometry", o.elevation_cell_m}};
  struct Loaded {
    std::string name;
    std::shared_ptr<const Map> map;
    double cell_m = 0, time_s = 0;
    const char* how = "file";  // built | cache | file
  };
  std::vector<Loaded> maps;
  for (const Entry& e : entries) {
    Loaded l{e.name, nullptr, e.cell, 0, "cache"};
    if (!std::filesystem::exists(sim::MapCachePath(world_file, e.kind, e.source, e.cell, cache))) l.how = "built";
    const auto t0 = Clock::now();
    l.map = sim::LoadOrBuildMap(world_file, e.kind, e.source, e.cell, cache);
    l.time_s = SecondsSince(t0);
    maps.push_back(l);
  }
  for (const std::string& file : o.extra_maps) {
    Loaded l{std::filesystem::path(file).filename().string(), nullptr, 0, 0, "file"};
    const auto t0 = Clock::now();
    l.map = LoadMap(file);
    l.time_s = SecondsSince(t0);
    l.cell_m = MapJson(*l.map).value("cell_m", 0.0);
    maps.push_back(l);
  }
  std::vector<const Map*> map_ptrs;
  for (const Loaded& l : maps) map_ptrs.push_back(l.map.get());
  const sim::MapAgreementResult r = sim::RunMapAgreement(world, map_ptrs, o.poses, o.seed);

  nlohmann::json j = {{"world", world_file.string()}, {"poses", r.poses}, {"beams", r.beams},
                      {"max_range_m", sim::kFanRangeM}, {"tilt_deg", {-45, 45}}, {"sensor_height_m", sim::kFanSensorHeightM},
                      {"seed", o.seed}, {"maps", nlohmann::json::array()}};
  AddMachineLoadJson(j, r.load);
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const sim::MapAgreement& a = r.maps[m];
    nlohmann::json mj = MapJson(*maps[m].map);
    mj["name"] = maps[m].name;
    mj["median_abs_error_m"] = a.median_abs_error_m;
    mj["p95_abs_error_m"] = a.p95_abs_error_m;
    mj["share_within_0_1m"] = a.share_within_0_1m;
    mj["share_truth_hits"] = a.share_truth_hits;
    mj["share_misses_agreeing"] = a.share_misses_agreeing;
    mj["by_surface"] = nlohmann::json::array();
    for (const sim::SurfaceAgreement& s : a.by_surface)
      mj["by_surface"].push_back({{"surface", s.surface}, {"beams", s.beams}, {"signed_median_m", s.signed_median_m},
                                  {"median_abs_error_m", s.median_abs_error_m}, {"share_within_0_1m", s.share_within_0_1m}});
    mj[std::string(maps[m].how) == "built" ? "build_time_s" : "load_time_s"] = maps[m].time_s;
    j["maps"].push_back(mj);
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("world %s: %d random ground poses, %zu beams (181-beam fans, tilt -45..+45 deg, %.0f m)\n",
              world_file.string().c_str(), r.poses, r.beams, sim::kFanRangeM);
  std::printf("error |map - exact laser| over beams whose exact ray hits (%.1f%% of beams); a map miss counts as %.0f m\n",
              100 * r.maps[0].share_truth_hits, sim::kFanRangeM);
  std::printf("%-18s %7s %10s %9s %10s %12s %s\n", "map", "cell_m", "median_m", "p95_m", "<=0.1m", "misses_agree",
              "map time");
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const sim::MapAgreement& a = r.maps[m];
    std::printf("%-18s %7.2f %10.3f %9.3f %9.1f%% %11.1f%% %.2f s (%s)\n", maps[m].name.c_str(), maps[m].cell_m,
                a.median_abs_error_m, a.p95_abs_error_m, 100 * a.share_within_0_1m, 100 * a.share_misses_agreeing,
                maps[m].time_s, maps[m].how);
  }
  std::printf("by surface (signed = map - exact: negative where the map's surface stands out towards the sensor)\n");
  for (std::size_t m = 0; m < maps.size(); ++m) {
    std::printf("%s\n", maps[m].name.c_str());
    std::printf("  %-16s %8s %14s %10s %8s\n", "surface", "beams", "signed_median", "median_m", "<=0.1m");
    for (const sim::SurfaceAgreement& s : r.maps[m].by_surface)
      std::printf("  %-16s %8zu %14.3f %10.3f %7.1f%%\n", s.surface.c_str(), s.beams, s.signed_median_m,
                  s.median_abs_error_m, 100 * s.share_within_0_1m);
  }
  std::printf("%s\n", MachineLoadLine(r.load).c_str());
}

}  // namespace

void RegisterMapCommands(CLI::App& app, CLI::App& bench, CliContext& /*ctx*/) {
  CLI::App* map = app.add_subcommand("map", "Build, inspect and preview localizer maps");
  map->require_subcommand(1);

  auto build = std::make_shared<BuildOptions>();
  CLI::App* b = map->add_subcommand("build", "Build an MLS or elevation map from a world");
  b->add_option("world", build->world, "World name (worlds/NAME.yaml) or file")->required();
  b->add_option("--kind", build->kind, "mls | elevation")->required()->check(CLI::IsMember({"mls", "elevation"}));
  b->add_option("--source", build->source, "geometry (exact) | aerial (survey with errors) | scans (mapping run)")
      ->required()
      ->check(CLI::IsMember({"geometry", "aerial", "scans"}));
  b->add_option("--scenario", build->scenario, "Scenario whose run provides the scans (--source scans)");
  b->add_option("--points", build->points, "PLY of world-frame points instead of a run (--source scans)");
  b->add_option("--cell", build->cell_m, "Cell size [m] (default 0.1 for mls, 0.25 for elevation)");
  b->add_option("--seed", build->seed, "Seed of the aerial errors (and of the mapping run when given)");
  b->add_flag("--exact", build->exact, "Aerial survey without errors");
  b->add_option("--samples", build->samples, "Probes per cell side");
  b->add_option("--threads", build->threads, "OpenMP threads (default all cores; the map does not depend on it)");
  b->add_option("--out", build->out, "Map file to write")->required();
  b->add_option("--png", build->png, "Also write a PNG preview");
  b->add_flag("--json", build->json, "Machine-readable output");
  b->callback([build] { BuildCommand(*build); });

  auto info_file = std::make_shared<std::string>();
  auto info_json = std::make_shared<bool>(false);
  CLI::App* i = map->add_subcommand("info", "Kind, cells, patches, memory, bounds and checksum of a map file");
  i->add_option("file", *info_file, "Map file")->required();
  i->add_flag("--json", *info_json, "Machine-readable output");
  i->callback([info_file, info_json] { InfoCommand(*info_file, *info_json); });

  auto render_file = std::make_shared<std::string>();
  auto render_out = std::make_shared<std::string>();
  CLI::App* r = map->add_subcommand("render", "Height-coloured PNG preview of a map file");
  r->add_option("file", *render_file, "Map file")->required();
  r->add_option("--out", *render_out, "PNG to write")->required();
  r->callback([render_file, render_out] { RenderCommand(*render_file, *render_out); });

  auto rc = std::make_shared<RaycastOptions>();
  CLI::App* br = bench.add_subcommand("raycast", "Map ray casting: rays/s for 181-beam fans from ground poses");
  br->add_option("--map", rc->map, "Map file")->required();
  br->add_flag("--json", rc->json, "Machine-readable output");
  br->add_option("--poses", rc->poses, "TUM file of sensor poses to cast from (default: random ground poses)");
  br->add_option("--dump", rc->dump, "Write every ray's origin, direction and range (CSV)");
  br->add_option("--threads", rc->threads, "Only this thread count (default: 1 and 2)");
  br->add_option("--fans", rc->fans, "Number of random poses (default 2000)");
  br->add_option("--seed", rc->seed, "Seed of the random poses");
  br->add_option("--min-seconds", rc->min_seconds, "Minimum timing per thread count (default 1 s)");
  br->add_flag("--compare-walks", rc->compare_walks,
               "MLS: time the walk with and without empty-space jumps on the same rays, alternating, and compare");
  br->add_flag("--compare-packet", rc->compare_packet,
               "MLS: time the AVX-512 packet walk and the scalar walk on the same rays, alternating, and compare");
  br->add_option("--jump-block", rc->jump_block_cells, "--compare-walks: jump block side [cells] (default 4)");
  br->add_option("--jump-slab", rc->jump_slab_m, "--compare-walks: jump slab height [m] (default 0.25)");
  br->callback([rc] { BenchRaycast(*rc); });

  auto ag = std::make_shared<AgreementOptions>();
  CLI::App* ba = bench.add_subcommand("map-agreement", "Map ray casts against the exact simulated laser");
  ba->add_option("--world", ag->world, "World (default campus)");
  ba->add_flag("--json", ag->json, "Machine-readable output");
  ba->add_option("--poses", ag->poses, "Random ground poses (default 1000)");
  ba->add_option("--seed", ag->seed, "Seed of the poses");
  ba->add_option("--cache", ag->cache, "Map cache folder (default $SIMLOC_MAP_CACHE or build/map_cache)");
  ba->add_option("--mls-cell", ag->mls_cell_m, "MLS cell [m] (default 0.1)");
  ba->add_option("--elevation-cell", ag->elevation_cell_m, "Elevation cell [m] (default 0.25)");
  ba->add_option("--map", ag->extra_maps, "Also compare this map file (repeatable), e.g. an MLS map from scans");
  ba->callback([ag] { BenchMapAgreement(*ag); });
}

}  // namespace simloc::cli
