// The Bullet heightfield for a Heightfield, shared by PhysicsWorld and its test so that the test checks the very
// construction the simulation uses (triangulation, scaling and Bullet's centring on the AABB mid-height).
#pragma once

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>

#include <memory>
#include <vector>

#include "sim/world/world_description.h"

namespace simloc::sim::internal {

struct TerrainShape {
  std::vector<float> heights_m;  // Bullet keeps a pointer to these: they live as long as the shape
  std::unique_ptr<btHeightfieldTerrainShape> shape;
  btTransform T_world_shape;
};

// Throws std::invalid_argument when the grid is smaller than 2x2 or the heights do not match cols * rows.
std::unique_ptr<TerrainShape> MakeTerrainShape(const Heightfield& terrain);

}  // namespace simloc::sim::internal
