// The walking-people ray-casting benchmark (see people_bench.h).
#include "sim/bench/people_bench.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>
#include <vector>

#include "localizer/common/input_error.h"
#include "sim/bench/ray_fans.h"
#include "sim/bench/machine_load.h"
#include "sim/world/walking_people.h"
#include "sim/world/world_raycaster.h"

namespace simloc::sim {
namespace {

struct Fan {
  double t_s = 0.0;
  Eigen::Vector3d origin;
  std::vector<Eigen::Vector3d> directions;
};

}  // namespace

void PeopleBenchParams::ValidateOrThrow() const {
  if (fans < 1 || fans > 1000000) throw InputError("--fans", 0, "", "must be 1..1000000");
  if (!(min_seconds > 0 && min_seconds <= 3600)) throw InputError("--seconds", 0, "", "must be in (0, 3600]");
}

PeopleBenchResult RunPeopleBench(const WorldDescription& world, const PeopleBenchParams& params) {
  params.ValidateOrThrow();
  if (world.people.empty()) throw InputError(world.source.string(), 0, "people", "the world has no walking people");
  PeopleBenchResult result;
  result.people = static_cast<int>(world.people.size());
  result.fans = params.fans;
  const WorldRaycaster caster(world);
  // Fan k at t = 0.25 k s, 3 m behind person k % P, 1 m over the ground, looking the way it walks.
  std::vector<Fan> fans(params.fans);
  for (int k = 0; k < params.fans; ++k) {
    Fan& f = fans[k];
    f.t_s = 0.25 * k;
    const WalkingPerson& p = world.people[k % world.people.size()];
    const Eigen::Isometry3d T = PersonStateAt(p, world.terrain, f.t_s).T_world_person;
    const Eigen::Vector3d forward = T.linear().col(0);
    f.origin = T.translation() - 3.0 * forward;
    f.origin.z() = world.terrain.HeightAt(f.origin.x(), f.origin.y()) + 1.0;
    for (int b = 0; b < kFanBeams; ++b) {
      const double a = -0.5 * 3.14159265358979323846 + b * 3.14159265358979323846 / (kFanBeams - 1);
      f.directions.push_back(T.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
    }
  }
  // One pass of one variant: 0 static only, 1 the overload without people, 2 with the people of each fan's time.
  std::vector<float> static_ranges, people_ranges;
  auto pass = [&](int variant, std::vector<float>* ranges) {
    if (ranges) ranges->clear();
    long person_hits = 0;
    for (const Fan& f : fans) {
      std::optional<DynamicShapes> people;
      if (variant == 2) {
        std::vector<int> owner;
        const std::vector<Shape> shapes = PeopleShapesAt(world, f.t_s, &owner);
        people.emplace(shapes, owner);
      }
      for (const Eigen::Vector3d& d : f.directions) {
        const std::optional<RayHit> hit = variant == 0   ? caster.CastFirst(f.origin, d, kFanRangeM)
                                          : variant == 1 ? caster.CastFirst(f.origin, d, kFanRangeM, nullptr)
                                                         : caster.CastFirst(f.origin, d, kFanRangeM, &*people);
        if (hit && hit->dynamic_group >= 0) ++person_hits;
        if (ranges) ranges->push_back(hit ? static_cast<float>(hit->range_m) : -1.0f);
      }
    }
    return person_hits;
  };
  pass(0, &static_ranges);  // warm-up, and the reference ranges
  result.person_hits = pass(2, &people_ranges);
  for (std::size_t i = 0; i < static_ranges.size(); ++i) {
    if (people_ranges[i] != static_ranges[i]) ++result.changed_beams;
  }
  const MachineLoadMeter meter;
  double wall[3] = {0, 0, 0}, cpu[3] = {0, 0, 0};
  while (result.passes < 3 || wall[0] < params.min_seconds || wall[1] < params.min_seconds ||
         wall[2] < params.min_seconds) {
    for (int v = 0; v < 3; ++v) {
      const auto w0 = std::chrono::steady_clock::now();
      const double c0 = ThreadCpuSeconds();
      pass(v, nullptr);
      cpu[v] += ThreadCpuSeconds() - c0;
      wall[v] += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    }
    ++result.passes;
  }
  result.load = meter.Finish();
  const double rays = static_cast<double>(result.passes) * params.fans * kFanBeams;
  PeopleBenchVariant* out[3] = {&result.static_only, &result.no_people, &result.with_people};
  for (int v = 0; v < 3; ++v) {
    out[v]->rays_per_s = rays / wall[v];
    out[v]->rays_per_cpu_s = rays / cpu[v];
  }
  return result;
}

}  // namespace simloc::sim
