// The MLS map from a mapping run's scans (see scan_map.h).
#include "sim/evaluation/scan_map.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "sim/mapping/map_builder.h"
#include "sim/mapping/map_cache.h"
#include "sim/scenario/run_sink.h"
#include "sim/scenario/scenario_runner.h"

namespace simloc::sim {
namespace {

// Bump when the mapping run or the binning changes what it produces, so old cache files are not reused.
constexpr int kScanMapVersion = 1;

// Collects the world-frame points of every scan at its ground-truth pose.
class PointCollector : public RunSink {
 public:
  explicit PointCollector(MappingRunPoints& out) : out_(out) {}
  void OnLaserScan(const LaserScan& scan, const ScanTruth& truth) override {
    const Eigen::Isometry3d T_world_laser = truth.T_world_base * truth.T_base_laser;
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      if (i < scan.max_range.size() && scan.max_range[i]) continue;
      const double r = scan.ranges_m[i], a = scan.angles_rad[i];
      out_.points_world.push_back((T_world_laser * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0)).cast<float>());
    }
    ++out_.scans;
  }

 private:
  MappingRunPoints& out_;
};

}  // namespace

MappingRunPoints CollectMappingRunPoints(const Scenario& mapping) {
  MappingRunPoints out;
  PointCollector collector(out);
  ScenarioRunner runner(mapping);
  runner.AddSink(&collector);
  runner.Run();
  out.sim_time_s = runner.time_s();
  return out;
}

MlsMap BuildScanMls(const WorldDescription& world, const std::vector<Eigen::Vector3f>& points_world, double cell_m) {
  PointsMlsParams params;
  params.cell_m = cell_m;
  params.grid = GridCoveringWorld(world, cell_m);
  return BuildMlsFromPoints(points_world, params);
}

std::shared_ptr<const Map> LoadOrBuildScanMap(const std::filesystem::path& mapping_scenario_file, double cell_m,
                                              const std::filesystem::path& cache_dir, std::ostream* log) {
  const Scenario mapping = LoadScenario(mapping_scenario_file);
  std::vector<std::filesystem::path> files = mapping.world.source_files;
  files.push_back(mapping_scenario_file);
  if (!mapping.robot_file.empty()) files.push_back(mapping.robot_file);
  std::ostringstream key;
  key.precision(17);
  key << "scan map v" << kScanMapVersion << " cell " << cell_m << " mapping run " << mapping.name << " seed "
      << mapping.seed << "\n"
      << WorldFilesKeyBytes(files);
  char cell[32];
  std::snprintf(cell, sizeof(cell), "%gm", cell_m);
  const std::string stem = mapping.world.name + "_mls_scans_" + mapping.name + "_" + cell;
  return LoadOrBuildMapByKey(stem, key.str(), cache_dir, log, [&] {
    const MappingRunPoints run = CollectMappingRunPoints(mapping);
    return std::make_unique<MlsMap>(BuildScanMls(mapping.world, run.points_world, cell_m));
  });
}

}  // namespace simloc::sim
