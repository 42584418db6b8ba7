// The map agreement benchmark (see map_agreement_bench.h).
#include "sim/bench/map_agreement_bench.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "localizer/common/input_error.h"
#include "sim/bench/ray_fans.h"
#include "sim/scenario/drivable_ground_config.h"
#include "sim/world/world_raycaster.h"

namespace simloc::sim {
namespace {

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// What the exact ray hit: the terrain, the object kind, a tree's trunk or canopy.
std::string SurfaceName(const WorldDescription& world, int shape) {
  if (shape < 0) return "terrain";
  const Shape& s = world.shapes[shape];
  if (s.object < 0) return "other";
  const std::string& kind = world.objects[s.object].kind;
  if (kind == "tree") return s.kind == ShapeKind::kSphere ? "canopy" : "trunk";
  return kind;
}

SurfaceAgreement Summarise(const std::string& name, const std::vector<double>& signed_errors) {
  SurfaceAgreement a;
  a.surface = name;
  a.beams = signed_errors.size();
  std::vector<double> abs_errors(signed_errors.size());
  for (std::size_t k = 0; k < signed_errors.size(); ++k) abs_errors[k] = std::abs(signed_errors[k]);
  a.signed_median_m = Quantile(signed_errors, 0.5);
  a.median_abs_error_m = Quantile(abs_errors, 0.5);
  a.share_within_0_1m =
      abs_errors.empty() ? 0 : double(std::count_if(abs_errors.begin(), abs_errors.end(), [](double e) { return e <= 0.1; })) / abs_errors.size();
  return a;
}

}  // namespace

MapAgreementResult RunMapAgreement(const WorldDescription& world, const std::vector<const Map*>& maps, int poses,
                                   uint64_t seed) {
  if (maps.empty() || std::find(maps.begin(), maps.end(), nullptr) != maps.end())
    throw std::invalid_argument("RunMapAgreement: maps must be non-empty and hold no null");
  if (poses < 1) throw InputError("<command line>", 0, "--poses", "must be >= 1");
  const MachineLoadMeter meter;
  const WorldRaycaster caster(world);
  // Poses on the first map's (multi-level) ground, shared by every map.
  DrivableGroundParams drivable;  // the Pioneer's footprint and height (robots/pioneer2at.yaml)
  drivable.terrain_extent = TerrainExtent(world);
  const std::vector<Eigen::Isometry3d> sensor_poses = RandomGroundPoses(*maps[0], poses, seed, drivable);
  std::vector<Ray> rays;
  for (const auto& T : sensor_poses) AppendFan(T, rays);
  std::vector<double> truth(rays.size());
  std::vector<int> truth_shape(rays.size(), -1);
  std::vector<uint8_t> truth_vertical(rays.size(), 0);
  const long n = static_cast<long>(rays.size());
#pragma omp parallel for schedule(dynamic, 181)
  for (long k = 0; k < n; ++k) {
    const auto hit = caster.CastFirst(rays[k].origin_m.cast<double>(), rays[k].direction.cast<double>(), kFanRangeM);
    truth[k] = hit ? hit->range_m : -1.0;
    if (hit) {
      truth_shape[k] = hit->shape;
      truth_vertical[k] = std::abs(hit->normal_world.z()) < std::sin(20.0 * M_PI / 180.0) ? 1 : 0;
    }
  }
  MapAgreementResult result;
  result.poses = static_cast<int>(sensor_poses.size());
  result.beams = rays.size();
  for (const Map* map : maps) {
    std::vector<float> ranges(rays.size());
    map->CastBatch(rays, kFanRangeM, ranges, 0);
    std::vector<double> errors;
    std::map<std::string, std::vector<double>> signed_by_surface;
    std::vector<double> signed_vertical;
    std::size_t misses = 0, both_miss = 0;
    for (std::size_t k = 0; k < rays.size(); ++k) {
      if (truth[k] < 0) {
        ++misses;
        both_miss += ranges[k] < 0 ? 1 : 0;
        continue;
      }
      const double r = ranges[k] < 0 ? kFanRangeM : ranges[k];
      errors.push_back(std::abs(r - truth[k]));
      signed_by_surface[SurfaceName(world, truth_shape[k])].push_back(r - truth[k]);
      if (truth_vertical[k]) signed_vertical.push_back(r - truth[k]);
    }
    MapAgreement a;
    a.median_abs_error_m = Quantile(errors, 0.5);
    a.p95_abs_error_m = Quantile(errors, 0.95);
    a.share_within_0_1m =
        errors.empty() ? 0 : double(std::count_if(errors.begin(), errors.end(), [](double e) { return e <= 0.1; })) / errors.size();
    a.share_truth_hits = double(errors.size()) / rays.size();
    a.share_misses_agreeing = misses ? double(both_miss) / misses : 1.0;
    for (const auto& [name, e] : signed_by_surface) a.by_surface.push_back(Summarise(name, e));
    a.by_surface.push_back(Summarise("vertical faces", signed_vertical));
    result.maps.push_back(a);
  }
  result.load = meter.Finish();
  return result;
}

}  // namespace simloc::sim
