// Tests for WorldRaycaster: each primitive against hand-computed geometry, the heightfield against brute force
// over all triangles, CastAll ordering, and agreement with Bullet's btCollisionWorld::rayTest.
#include "sim/world/world_raycaster.h"

#include <btBulletCollisionCommon.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <set>

#include "sim/world/internal/world_terrain.h"

namespace simloc::sim {
namespace {

constexpr double kTol = 1e-9;
constexpr double kPi = 3.14159265358979323846;

Shape MakeBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half, double yaw = 0.0) {
  Shape s;
  s.kind = ShapeKind::kBox;
  s.T_world_shape = Eigen::Translation3d(center) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  s.half_extents_m = half;
  return s;
}

Shape MakeRound(ShapeKind kind, const Eigen::Vector3d& center, double radius, double half_height = 0.5,
                const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Shape s;
  s.kind = kind;
  s.T_world_shape = Eigen::Translation3d(center) * Eigen::Isometry3d(R);
  s.radius_m = radius;
  s.half_height_m = half_height;
  return s;
}

// A world with no terrain (empty heightfield) and the given shapes.
WorldDescription ShapesOnly(std::vector<Shape> shapes) {
  WorldDescription w;
  w.materials.push_back(Material{});
  for (std::size_t i = 0; i < shapes.size(); ++i) shapes[i].object = static_cast<int>(i);
  w.shapes = std::move(shapes);
  return w;
}

TEST(WorldRaycasterTest, RotatedBoxHitRangeAndNormal) {
  // A 2 x 2 x 2 box yawed 45 deg at x = 10: its near edge points at the origin, at 10 - sqrt(2).
  const WorldDescription w = ShapesOnly({MakeBox({10, 0, 0}, {1, 1, 1}, kPi / 4)});
  const WorldRaycaster rc(w);
  const auto hit = rc.CastFirst({0, 0.5, 0}, {1, 0, 0}, 30.0);
  ASSERT_TRUE(hit);
  // Face x' = -1 in the box frame; along y = 0.5 the face is at x = 10 - sqrt(2) + 0.5.
  EXPECT_NEAR(hit->range_m, 10 - std::sqrt(2.0) + 0.5, kTol);
  EXPECT_NEAR(hit->normal_world.x(), -std::sqrt(0.5), kTol);
  EXPECT_NEAR(hit->normal_world.y(), std::sqrt(0.5), kTol);
  EXPECT_EQ(hit->shape, 0);
  EXPECT_FALSE(rc.CastFirst({0, 0.5, 0}, {1, 0, 0}, 8.0));   // out of range
  EXPECT_FALSE(rc.CastFirst({0, 0.5, 0}, {-1, 0, 0}, 30.0));  // behind
  EXPECT_FALSE(rc.CastFirst({0, 0.5, 1.5}, {1, 0, 0}, 30.0));  // above
}

TEST(WorldRaycasterTest, CylinderSideAndCaps) {
  const WorldDescription w = ShapesOnly({MakeRound(ShapeKind::kCylinder, {5, 0, 1}, 0.5, 1.0)});
  const WorldRaycaster rc(w);
  auto side = rc.CastFirst({0, 0.3, 1.2}, {1, 0, 0}, 30);
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->range_m, 5 - std::sqrt(0.25 - 0.09), kTol);
  EXPECT_NEAR(side->normal_world.x(), -0.8, kTol);
  EXPECT_NEAR(side->normal_world.y(), 0.6, kTol);
  auto top = rc.CastFirst({5.2, 0.1, 10}, {0, 0, -1}, 30);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->range_m, 8.0, kTol);
  EXPECT_NEAR(top->normal_world.z(), 1.0, kTol);
  auto bottom = rc.CastFirst({5.2, 0.1, -3}, {0, 0, 1}, 30);
  ASSERT_TRUE(bottom);
  EXPECT_NEAR(bottom->range_m, 3.0, kTol);
  EXPECT_NEAR(bottom->normal_world.z(), -1.0, kTol);
  // Oblique onto the cap: from (5, 0, 4) towards (5.3, 0, 2): cap at z = 2 reached at t = |(0.3, 0, -2)|.
  const Eigen::Vector3d d = Eigen::Vector3d(0.3, 0, -2).normalized();
  auto cap = rc.CastFirst({5, 0, 4}, d, 30);
  ASSERT_TRUE(cap);
  EXPECT_NEAR(cap->range_m, std::sqrt(0.09 + 4.0), kTol);
  EXPECT_FALSE(rc.CastFirst({0, 0, 2.1}, {1, 0, 0}, 30));  // passes just over the top
}

TEST(WorldRaycasterTest, TiltedCylinder) {
  // Axis along world x (pitched 90 deg): a vertical ray hits the curved side at the top.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const WorldDescription w = ShapesOnly({MakeRound(ShapeKind::kCylinder, {0, 0, 0}, 1.0, 3.0, R)});
  const WorldRaycaster rc(w);
  auto hit = rc.CastFirst({2.5, 0, 5}, {0, 0, -1}, 30);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range_m, 4.0, kTol);
  EXPECT_NEAR(hit->normal_world.z(), 1.0, kTol);
  EXPECT_FALSE(rc.CastFirst({3.5, 0, 5}, {0, 0, -1}, 30));  // beyond the end cap
  auto cap = rc.CastFirst({10, 0.2, 0.1}, {-1, 0, 0}, 30);
  ASSERT_TRUE(cap);
  EXPECT_NEAR(cap->range_m, 7.0, kTol);
  EXPECT_NEAR(cap->normal_world.x(), 1.0, kTol);
}

TEST(WorldRaycasterTest, Sphere) {
  const WorldDescription w = ShapesOnly({MakeRound(ShapeKind::kSphere, {0, 0, 10}, 2.0)});
  const WorldRaycaster rc(w);
  auto hit = rc.CastFirst({1, 0, 0}, {0, 0, 1}, 30);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range_m, 10 - std::sqrt(3.0), kTol);
  EXPECT_NEAR(hit->normal_world.x(), 0.5, kTol);
  EXPECT_NEAR(hit->normal_world.z(), -std::sqrt(3.0) / 2, kTol);
  EXPECT_FALSE(rc.CastFirst({2.01, 0, 0}, {0, 0, 1}, 30));
}

TEST(WorldRaycasterTest, CapsuleBodyAndEnds) {
  // Vertical capsule: straight part z in [-1, 1] around z = 3, radius 0.5.
  const WorldDescription w = ShapesOnly({MakeRound(ShapeKind::kCapsule, {0, 0, 3}, 0.5, 1.0)});
  const WorldRaycaster rc(w);
  auto body = rc.CastFirst({-5, 0, 3.5}, {1, 0, 0}, 30);
  ASSERT_TRUE(body);
  EXPECT_NEAR(body->range_m, 4.5, kTol);
  EXPECT_NEAR(body->normal_world.x(), -1.0, kTol);
  auto top = rc.CastFirst({0.3, 0, 10}, {0, 0, -1}, 30);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->range_m, 10 - (4 + std::sqrt(0.25 - 0.09)), kTol);
  EXPECT_NEAR(top->normal_world.x(), 0.6, kTol);
  // A horizontal ray through the upper hemisphere at z = 4.3.
  auto end = rc.CastFirst({-5, 0, 4.3}, {1, 0, 0}, 30);
  ASSERT_TRUE(end);
  EXPECT_NEAR(end->range_m, 5 - std::sqrt(0.25 - 0.09), kTol);
  EXPECT_FALSE(rc.CastFirst({-5, 0, 4.51}, {1, 0, 0}, 30));
  // CastAll through the full length: enter at the bottom pole, leave at the top pole.
  const auto all = rc.CastAll({0, 0, -1}, {0, 0, 1}, 30);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].range_m, 2.5, kTol);
  EXPECT_TRUE(all[0].entering);
  EXPECT_NEAR(all[1].range_m, 5.5, kTol);
  EXPECT_FALSE(all[1].entering);
}

TEST(WorldRaycasterTest, StartInsideReportsExitFacingOrigin) {
  const WorldDescription w = ShapesOnly({MakeBox({0, 0, 0}, {2, 1, 1})});
  const WorldRaycaster rc(w);
  auto hit = rc.CastFirst({0.5, 0, 0}, {1, 0, 0}, 30);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range_m, 1.5, kTol);
  EXPECT_NEAR(hit->normal_world.x(), -1.0, kTol);  // the inside of the far face, facing the origin
  const auto all = rc.CastAll({0.5, 0, 0}, {1, 0, 0}, 30);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_FALSE(all[0].entering);
  EXPECT_NEAR(all[0].range_m, 1.5, kTol);
}

Heightfield RandomTerrain(int cols, int rows, double cell, uint64_t seed) {
  internal::ProceduralTerrainParams p;
  p.grid = {(cols - 1) * cell, (rows - 1) * cell, -3.0, -2.0, cell};
  p.octaves = {{6.0, 1.5}, {1.5, 0.4}};
  p.seed = seed;
  return internal::GenerateProceduralTerrain(p);
}

// Every triangle of the heightfield, nearest hit.
std::optional<double> BruteForceTerrain(const Heightfield& hf, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                        double max_range, std::vector<double>* all = nullptr) {
  std::optional<double> best;
  auto tri = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    // Plane intersection then an inside test with barycentric coordinates (independent of the caster's method).
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double denom = n.dot(d);
    if (std::abs(denom) < 1e-15) return;
    const double t = n.dot(a - o) / denom;
    if (t < 0 || t > max_range) return;
    const Eigen::Vector3d p = o + t * d;
    const double area = n.norm();
    const double wa = (c - b).cross(p - b).dot(n) / (area * area);
    const double wb = (a - c).cross(p - c).dot(n) / (area * area);
    const double wc = 1 - wa - wb;
    if (wa < -1e-12 || wb < -1e-12 || wc < -1e-12) return;
    if (all) all->push_back(t);
    if (!best || t < *best) best = t;
  };
  for (int j = 0; j + 1 < hf.rows; ++j) {
    for (int i = 0; i + 1 < hf.cols; ++i) {
      const double x = hf.origin_x_m + i * hf.cell_m, y = hf.origin_y_m + j * hf.cell_m, c = hf.cell_m;
      const Eigen::Vector3d p00(x, y, hf.At(i, j)), p10(x + c, y, hf.At(i + 1, j)), p01(x, y + c, hf.At(i, j + 1)),
          p11(x + c, y + c, hf.At(i + 1, j + 1));
      tri(p00, p10, p11);
      tri(p00, p11, p01);
    }
  }
  return best;
}

TEST(WorldRaycasterTest, HeightfieldMatchesBruteForceOnRandomRays) {
  WorldDescription w;
  w.materials.push_back(Material{});
  w.terrain = RandomTerrain(41, 33, 0.25, 7);
  const WorldRaycaster rc(w);
  std::mt19937_64 rng(123);
  std::uniform_real_distribution<double> ux(-4, 8), uy(-3, 7), uz(-2, 4), ud(-1, 1);
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector3d o(ux(rng), uy(rng), uz(rng));
    Eigen::Vector3d d(ud(rng), ud(rng), ud(rng));
    if (k % 5 == 0) d = Eigen::Vector3d(ud(rng) * 0.01, ud(rng) * 0.01, -1);  // near-vertical, map-builder style
    d.normalize();
    const auto expected = BruteForceTerrain(w.terrain, o, d, 20.0);
    const auto got = rc.CastFirst(o, d, 20.0);
    ASSERT_EQ(expected.has_value(), got.has_value()) << "ray " << k;
    if (expected) {
      ++hits;
      EXPECT_NEAR(got->range_m, *expected, 1e-9) << "ray " << k;
      EXPECT_EQ(got->shape, -1);
      EXPECT_LE(got->normal_world.dot(d), 0.0);
      const Eigen::Vector3d p = o + got->range_m * d;
      EXPECT_NEAR(p.z(), w.terrain.HeightAt(p.x(), p.y()), 1e-9);  // agrees with the documented diagonal
    }
    // CastAll finds every crossing.
    std::vector<double> all_expected;
    BruteForceTerrain(w.terrain, o, d, 20.0, &all_expected);
    std::sort(all_expected.begin(), all_expected.end());
    all_expected.erase(std::unique(all_expected.begin(), all_expected.end(),
                                   [](double a, double b) { return std::abs(a - b) < 1e-9; }),
                       all_expected.end());
    const auto all = rc.CastAll(o, d, 20.0);
    ASSERT_EQ(all.size(), all_expected.size()) << "ray " << k;
    for (std::size_t i = 0; i < all.size(); ++i) EXPECT_NEAR(all[i].range_m, all_expected[i], 1e-9);
  }
  EXPECT_GT(hits, 500);
}

TEST(WorldRaycasterTest, CastAllSortedWithTerrainAboveAndBelow) {
  // Flat ground at z = 0 under a box floating at z in [2, 3] and a sphere around z = 6.
  WorldDescription w = ShapesOnly({MakeBox({0, 0, 2.5}, {1, 1, 0.5}), MakeRound(ShapeKind::kSphere, {0, 0, 6}, 1.0)});
  w.terrain = internal::MakeFlatTerrain({20, 20, -10, -10, 1.0}, 0.0);
  const WorldRaycaster rc(w);
  // Straight down onto a grid vertex: six triangles meet there, one crossing must come out.
  const auto down = rc.CastAll({0.0, 0.0, 10}, {0, 0, -1}, 20);
  ASSERT_EQ(down.size(), 5u);
  const double expected_down[] = {3, 5, 7, 8, 10};
  const bool entering_down[] = {true, false, true, false, true};
  const int shape_down[] = {1, 1, 0, 0, -1};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(down[i].range_m, expected_down[i], 1e-6) << i;
    EXPECT_EQ(down[i].entering, entering_down[i]) << i;
    EXPECT_EQ(down[i].shape, shape_down[i]) << i;
  }
  // From below the ground upwards, the terrain counts as leaving.
  const auto up = rc.CastAll({0.1, 0.1, -1}, {0, 0, 1}, 20);
  ASSERT_EQ(up.size(), 5u);
  EXPECT_FALSE(up[0].entering);
  EXPECT_EQ(up[0].shape, -1);
  EXPECT_NEAR(up[0].range_m, 1.0, 1e-9);
  for (std::size_t i = 1; i < up.size(); ++i) EXPECT_LE(up[i - 1].range_m, up[i].range_m);
  // CastFirst from above finds the sphere top.
  auto first = rc.CastFirst({0.0, 0.0, 10}, {0, 0, -1}, 20);
  ASSERT_TRUE(first);
  EXPECT_NEAR(first->range_m, 3.0, 1e-9);
  EXPECT_EQ(first->shape, 1);
}

// ---- agreement with Bullet ----

WorldDescription RandomWorld(uint64_t seed) {
  WorldDescription w;
  w.materials.push_back(Material{});
  w.terrain = RandomTerrain(61, 49, 0.5, seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-2, 27), uy(-1, 21), uz(0, 3), us(0.2, 1.5), ua(-kPi, kPi);
  for (int k = 0; k < 60; ++k) {
    Shape s;
    s.kind = static_cast<ShapeKind>(k % 4);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(ua(rng), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(ua(rng) * 0.3, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(ua(rng) * 0.3, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    s.T_world_shape = Eigen::Translation3d(ux(rng), uy(rng), uz(rng)) * Eigen::Isometry3d(R);
    s.half_extents_m = Eigen::Vector3d(us(rng), us(rng), us(rng));
    s.radius_m = us(rng) * 0.6;
    s.half_height_m = us(rng);
    s.object = k;
    w.shapes.push_back(s);
  }
  return w;
}

struct BulletWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<float> heights;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;

  void Add(btCollisionShape* shape, const btTransform& T, int index) {
    shapes.emplace_back(shape);
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(shape);
    obj->setWorldTransform(T);
    obj->setUserIndex(index);
    world.addCollisionObject(obj.get());
    objects.push_back(std::move(obj));
  }
};

btTransform ToBullet(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  btMatrix3x3 B(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  return btTransform(B, btVector3(T.translation().x(), T.translation().y(), T.translation().z()));
}

void BuildBullet(const WorldDescription& w, bool flip_quad_edges, BulletWorld* bw) {
  const Heightfield& hf = w.terrain;
  bw->heights = hf.heights_m;
  const auto [lo, hi] = std::minmax_element(hf.heights_m.begin(), hf.heights_m.end());
  // The typed float constructor: the legacy (void*, PHY_FLOAT) one reads btScalar, i.e. double, data here.
  auto* terrain = new btHeightfieldTerrainShape(hf.cols, hf.rows, bw->heights.data(), *lo, *hi, 2, flip_quad_edges);
  terrain->setLocalScaling(btVector3(hf.cell_m, hf.cell_m, 1.0));
  // No buildAccelerator(): with it, Bullet 3.24 misses some terrain hits of rising rays that both the brute
  // force and the plain traversal find.
  // Bullet centres the grid on its AABB: x in [-(cols-1)/2, (cols-1)/2] cells, z about (min+max)/2.
  const btVector3 centre(0.5 * (hf.origin_x_m + hf.max_x_m()), 0.5 * (hf.origin_y_m + hf.max_y_m()), 0.5 * (*lo + *hi));
  bw->Add(terrain, btTransform(btMatrix3x3::getIdentity(), centre), -1);
  for (std::size_t k = 0; k < w.shapes.size(); ++k) {
    const Shape& s = w.shapes[k];
    btCollisionShape* shape = nullptr;
    switch (s.kind) {
      case ShapeKind::kBox: {
        // Bullet's subsimplex ray cast reports false hits on margin-free btBoxShapes and the GJK cast is
        // millimetres off elsewhere; the box as 12 triangles is tested exactly by btTriangleRaycastCallback.
        auto mesh = std::make_unique<btTriangleMesh>();
        const Eigen::Vector3d& h = s.half_extents_m;
        auto corner = [&](int c) { return btVector3((c & 1 ? 1 : -1) * h.x(), (c & 2 ? 1 : -1) * h.y(), (c & 4 ? 1 : -1) * h.z()); };
        const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
        for (const auto& f : faces) {
          mesh->addTriangle(corner(f[0]), corner(f[1]), corner(f[2]));
          mesh->addTriangle(corner(f[0]), corner(f[2]), corner(f[3]));
        }
        shape = new btBvhTriangleMeshShape(mesh.get(), true);
        bw->meshes.push_back(std::move(mesh));
        break;
      }
      case ShapeKind::kSphere: shape = new btSphereShape(s.radius_m); break;
      case ShapeKind::kCylinder: {
        auto* cylinder = new btCylinderShapeZ(btVector3(s.radius_m, s.radius_m, s.half_height_m));
        cylinder->setMargin(0);  // with a margin Bullet rounds the rims
        shape = cylinder;
        break;
      }
      case ShapeKind::kCapsule: {
        // btCapsuleShape is all margin, and the subsimplex ray cast is centimetres off on it; the same solid as
        // a compound of exact parts is a fair reference.
        auto* compound = new btCompoundShape();
        auto* body = new btCylinderShapeZ(btVector3(s.radius_m, s.radius_m, s.half_height_m));
        body->setMargin(0);
        compound->addChildShape(btTransform::getIdentity(), body);
        for (double z : {s.half_height_m, -s.half_height_m}) {
          compound->addChildShape(btTransform(btMatrix3x3::getIdentity(), btVector3(0, 0, z)), new btSphereShape(s.radius_m));
        }
        for (int c = 0; c < compound->getNumChildShapes(); ++c) bw->shapes.emplace_back(compound->getChildShape(c));
        shape = compound;
        break;
      }
    }
    bw->Add(shape, ToBullet(s.T_world_shape), static_cast<int>(k));
  }
}

std::optional<std::pair<double, int>> BulletCast(BulletWorld& bw, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                                 double range) {
  const btVector3 from(o.x(), o.y(), o.z()), to(o.x() + d.x() * range, o.y() + d.y() * range, o.z() + d.z() * range);
  btCollisionWorld::ClosestRayResultCallback cb(from, to);
  // Double precision: the default subsimplex convex cast is exact; the GJK variant misses millimetres.
  bw.world.rayTest(from, to, cb);
  if (!cb.hasHit()) return std::nullopt;
  return std::make_pair(cb.m_closestHitFraction * range, cb.m_collisionObject->getUserIndex());
}

// Which Bullet flipQuadEdges setting reproduces our diagonal: count disagreements on terrain-only rays.
int TerrainDisagreements(bool flip) {
  WorldDescription w;
  w.materials.push_back(Material{});
  w.terrain = RandomTerrain(21, 21, 0.5, 3);
  BulletWorld bw;
  BuildBullet(w, flip, &bw);
  const WorldRaycaster rc(w);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> ux(-3, 7), uy(-2, 8), ud(-0.3, 0.3);
  int bad = 0;
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d o(ux(rng), uy(rng), 5.0);
    const Eigen::Vector3d d = Eigen::Vector3d(ud(rng), ud(rng), -1).normalized();
    const auto a = rc.CastFirst(o, d, 20);
    const auto b = BulletCast(bw, o, d, 20);
    if (a.has_value() != b.has_value() || (a && std::abs(a->range_m - b->first) > 1e-6)) ++bad;
  }
  return bad;
}

TEST(WorldRaycasterTest, BulletHeightfieldDiagonalIsFlipQuadEdges) {
  // Our documented diagonal (i, j)-(i+1, j+1) is Bullet's flipQuadEdges = true; the default differs.
  EXPECT_EQ(TerrainDisagreements(true), 0);
  EXPECT_GT(TerrainDisagreements(false), 10);
}

TEST(WorldRaycasterTest, AgreesWithBulletOnRandomWorld) {
  const WorldDescription w = RandomWorld(5);
  BulletWorld bw;
  BuildBullet(w, true, &bw);
  const WorldRaycaster rc(w);
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> ux(-3, 28), uy(-2, 22), uz(0.2, 4), ud(-1, 1);
  int compared = 0, shape_hits = 0;
  for (int k = 0; k < 4000; ++k) {
    Eigen::Vector3d o(ux(rng), uy(rng), uz(rng));
    o.z() += w.terrain.HeightAt(o.x(), o.y());  // a sensor above the ground
    const Eigen::Vector3d d = Eigen::Vector3d(ud(rng), ud(rng), ud(rng) * 0.5).normalized();
    // Bullet reports no hit for rays starting inside a convex shape; compare from outside only. The origin is
    // inside a shape when the ray leaves it before entering it.
    bool inside = false;
    std::set<int> entered;
    for (const auto& c : rc.CastAll(o, d, 100)) {
      if (c.shape < 0) continue;
      if (c.entering) entered.insert(c.shape);
      else inside = inside || !entered.count(c.shape);
    }
    if (inside) continue;
    const auto a = rc.CastFirst(o, d, 30);
    const auto b = BulletCast(bw, o, d, 30);
    EXPECT_EQ(a.has_value(), b.has_value()) << "ray " << k << " o " << o.transpose() << " d " << d.transpose()
                                             << " bullet " << (b ? b->first : -1) << " obj " << (b ? b->second : -9) << " ours " << (a ? a->shape : -9) << " kind "
                                             << (a && a->shape >= 0 ? static_cast<int>(w.shapes[a->shape].kind) : -1);
    if (!a || !b) continue;
    ++compared;
    shape_hits += a->shape >= 0;
    EXPECT_NEAR(a->range_m, b->first, 1e-3) << "ray " << k << " shape " << a->shape << " vs " << b->second << " kinds "
        << (a->shape >= 0 ? static_cast<int>(w.shapes[a->shape].kind) : -1) << " "
        << (b->second >= 0 ? static_cast<int>(w.shapes[b->second].kind) : -1);
  }
  EXPECT_GT(compared, 1200);
  EXPECT_GT(shape_hits, 300);
}

TEST(WorldRaycasterTest, ConcurrentCastsAgree) {
  const WorldDescription w = RandomWorld(11);
  const WorldRaycaster rc(w);
  std::vector<double> serial(2000), parallel(2000);
  auto ray = [](int k) {
    std::mt19937_64 rng(k);
    std::uniform_real_distribution<double> u(-1, 1);
    return std::make_pair(Eigen::Vector3d(12 + 10 * u(rng), 10 + 8 * u(rng), 1.0),
                          Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng)).normalized());
  };
  for (int k = 0; k < 2000; ++k) {
    const auto [o, d] = ray(k);
    const auto h = rc.CastFirst(o, d, 30);
    serial[k] = h ? h->range_m : -1;
  }
#pragma omp parallel for
  for (int k = 0; k < 2000; ++k) {
    const auto [o, d] = ray(k);
    const auto h = rc.CastFirst(o, d, 30);
    parallel[k] = h ? h->range_m : -1;
  }
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace simloc::sim
