// WorldRaycaster: exact ray casting against a WorldDescription (analytic primitives plus the triangulated
// heightfield), with a uniform-grid acceleration structure. It is the simulator's laser (faster than Bullet's
// ray tests; a test keeps the two agreeing) and the map builders' probe (all crossings along a vertical ray).
// Immutable after construction; all const methods are thread-safe.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "sim/world/world_description.h"

namespace simloc::sim {

struct RayHit {
  double range_m = 0.0;
  Eigen::Vector3d normal_world = Eigen::Vector3d::UnitZ();  // facing the ray origin
  int shape = -1;                                           // index into shapes; -1 for the terrain
  int dynamic_group = -1;  // a DynamicShapes hit: its group (the walking person); shape is -1 then
};

// One boundary crossing along a ray: entering (or, for open surfaces like the terrain, hitting from above)
// or leaving a solid.
struct RayCrossing {
  double range_m = 0.0;
  bool entering = true;
  int shape = -1;  // -1 for the terrain
};

// Moving primitives at one instant (the walking people of a world at one tick, walking_people.h), cast beside
// the static grid: a short list in groups (one person each), each group behind its bounding box, so a beam
// that passes no person costs one box test per person. Built per laser scan; immutable, thread-safe.
class DynamicShapes {
 public:
  DynamicShapes();
  // group_of_shape[k]: the group of shapes[k] (>= 0); the same size as shapes.
  DynamicShapes(const std::vector<Shape>& shapes, const std::vector<int>& group_of_shape);
  ~DynamicShapes();
  DynamicShapes(DynamicShapes&&) noexcept;
  DynamicShapes& operator=(DynamicShapes&&) noexcept;

  bool empty() const;
  // The nearest surface along the unit direction within max_range_m (shape -1, dynamic_group set).
  std::optional<RayHit> CastFirst(const Eigen::Vector3d& origin_world, const Eigen::Vector3d& direction_world,
                                  double max_range_m) const;

 private:
  struct Data;
  std::unique_ptr<Data> data_;
};

class WorldRaycaster {
 public:
  explicit WorldRaycaster(const WorldDescription& world);
  ~WorldRaycaster();
  WorldRaycaster(const WorldRaycaster&) = delete;
  WorldRaycaster& operator=(const WorldRaycaster&) = delete;

  // First surface along the unit direction within max_range_m.
  std::optional<RayHit> CastFirst(const Eigen::Vector3d& origin_world, const Eigen::Vector3d& direction_world,
                                  double max_range_m) const;
  // Same, with the moving shapes of `dynamic` (may be null or empty: then exactly the static cast) seen too.
  std::optional<RayHit> CastFirst(const Eigen::Vector3d& origin_world, const Eigen::Vector3d& direction_world,
                                  double max_range_m, const DynamicShapes* dynamic) const;

  // Every crossing within max_range_m, sorted by range. A ray starting inside a solid reports its exit only.
  std::vector<RayCrossing> CastAll(const Eigen::Vector3d& origin_world, const Eigen::Vector3d& direction_world,
                                   double max_range_m) const;

  const WorldDescription& world() const { return world_; }

 private:
  struct Impl;
  const WorldDescription& world_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace simloc::sim
