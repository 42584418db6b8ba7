// Bullet heightfield construction (see physics_terrain.h).
#include "sim/physics/internal/physics_terrain.h"

#include <algorithm>
#include <stdexcept>

namespace simloc::sim::internal {

std::unique_ptr<TerrainShape> MakeTerrainShape(const Heightfield& hf) {
  if (hf.cols < 2 || hf.rows < 2 || hf.heights_m.size() != static_cast<std::size_t>(hf.cols) * hf.rows) {
    throw std::invalid_argument("terrain needs at least 2x2 samples and cols * rows heights");
  }
  auto t = std::make_unique<TerrainShape>();
  t->heights_m = hf.heights_m;
  const auto [lo, hi] = std::minmax_element(t->heights_m.begin(), t->heights_m.end());
  const double min_h = *lo;
  const double max_h = std::max<double>(*hi, min_h + 1e-6);  // a zero-height AABB upsets the broadphase
  // flipQuadEdges = true splits each quad along (i, j)-(i+1, j+1) as sim/world_description.h documents; Bullet's
  // default (false) uses the other diagonal (checked by tests/sim/physics_world_test.cc).
  t->shape = std::make_unique<btHeightfieldTerrainShape>(hf.cols, hf.rows, t->heights_m.data(), min_h, max_h, 2,
                                                         true);
  t->shape->setLocalScaling(btVector3(hf.cell_m, hf.cell_m, 1.0));
  t->shape->buildAccelerator();
  // Bullet centres the shape on its AABB: x/y on the grid's middle, z on the middle of the height range.
  t->T_world_shape.setIdentity();
  t->T_world_shape.setOrigin(btVector3(hf.origin_x_m + 0.5 * (hf.cols - 1) * hf.cell_m,
                                       hf.origin_y_m + 0.5 * (hf.rows - 1) * hf.cell_m, 0.5 * (min_h + max_h)));
  return t;
}

}  // namespace simloc::sim::internal
