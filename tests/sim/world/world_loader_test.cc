// Tests for the world loader: tiny inline worlds for each part of the format, and strict error reporting.
#include "sim/world/world_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>

#include "localizer/common/input_error.h"
#include "sim/world/internal/world_terrain.h"
#include "sim/world/world_raycaster.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

constexpr double kTol = 1e-9;
constexpr double kPi = 3.14159265358979323846;

const char* kMaterials = R"(
materials:
  - {name: concrete, color: [0.6, 0.6, 0.6], texture: concrete, texture_scale_m: 2}
  - {name: bark, color: [0.4, 0.3, 0.2], texture: bark}
  - {name: leaves, color: [0.2, 0.5, 0.2], texture: foliage, roughness: 1.0}
  - {name: poster_a, texture: poster, texture_seed: 7}
)";

WorldDescription Load(const std::string& body) { return LoadWorldFromString(std::string(kMaterials) + body, "t.yaml"); }

void ExpectError(const std::string& yaml, const std::string& key, int line = -1) {
  try {
    LoadWorldFromString(yaml, "bad.yaml");
    FAIL() << "expected InputError for key " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  }
}

TEST(WorldLoaderTest, FlatWorldWithBox) {
  const WorldDescription w = Load(R"(
name: tiny
seed: 3
terrain:
  material: concrete
  flat: {size: [20, 10], origin: [-5, -5], height_m: 0.5, cell_m: 2}
objects:
  - {kind: box, name: crate, material: concrete, xyz: [2, 1, 1.5], rpy_deg: [0, 0, 90], size: [1, 2, 3]}
)");
  EXPECT_EQ(w.name, "tiny");
  EXPECT_EQ(w.seed, 3u);
  EXPECT_EQ(w.materials[0].name, "default");
  EXPECT_EQ(w.FindMaterial("leaves"), 3);
  EXPECT_EQ(w.materials[3].texture, TextureKind::kFoliage);
  EXPECT_EQ(w.materials[4].texture_seed, 7u);
  EXPECT_EQ(w.terrain.cols, 11);
  EXPECT_EQ(w.terrain.rows, 6);
  EXPECT_DOUBLE_EQ(w.terrain.max_x_m(), 15.0);
  EXPECT_DOUBLE_EQ(w.terrain.HeightAt(3, 2), 0.5);
  EXPECT_EQ(w.terrain.material, 1);
  ASSERT_EQ(w.shapes.size(), 1u);
  ASSERT_EQ(w.objects.size(), 1u);
  EXPECT_EQ(w.objects[0].name, "crate");
  EXPECT_EQ(w.objects[0].num_shapes, 1);
  const Eigen::AlignedBox3d b = ShapeBounds(w.shapes[0]);
  // Yawed 90 deg: the 1 x 2 footprint becomes 2 x 1.
  EXPECT_NEAR(b.sizes().x(), 2.0, kTol);
  EXPECT_NEAR(b.sizes().y(), 1.0, kTol);
  EXPECT_NEAR(b.center().z(), 1.5, kTol);
}

TEST(WorldLoaderTest, OnGroundPutsTheBaseOnTheTerrain) {
  const WorldDescription w = Load(R"(
terrain: {flat: {size: [10, 10], height_m: 2.0}}
objects:
  - {kind: sphere, material: concrete, xy: [0, 0], on_ground: true, radius_m: 0.5}
  - {kind: cylinder, material: concrete, xyz: [1, 0, 0.25], on_ground: true, radius_m: 0.2, height_m: 1}
  - {kind: capsule, material: concrete, xyz: [2, 0, 0], rpy_deg: [90, 0, 0], on_ground: true, radius_m: 0.2, height_m: 1}
)");
  ASSERT_EQ(w.shapes.size(), 3u);
  EXPECT_NEAR(ShapeBounds(w.shapes[0]).min().z(), 2.0, kTol);
  EXPECT_NEAR(ShapeBounds(w.shapes[1]).min().z(), 2.25, kTol);
  EXPECT_NEAR(ShapeBounds(w.shapes[2]).min().z(), 2.0, kTol);  // lying capsule: its side touches the ground
  EXPECT_NEAR(ShapeBounds(w.shapes[2]).sizes().y(), 1.4, kTol);
}

TEST(WorldLoaderTest, TreeCanopyOverhangsWithClearance) {
  const WorldDescription w = Load(R"(
objects:
  - {kind: tree, material: bark, canopy_material: leaves, xy: [0, 0], trunk_radius_m: 0.2, trunk_height_m: 2.5,
     canopy_radius_m: 2.0, canopy_spheres: 3}
)");
  ASSERT_EQ(w.objects[0].num_shapes, 4);
  EXPECT_EQ(w.shapes[0].kind, ShapeKind::kCylinder);
  EXPECT_EQ(w.shapes[0].material, w.FindMaterial("bark"));
  const WorldRaycaster rc(w);
  // Under the canopy, 1.5 m from the trunk: a vertical ray finds the canopy bottom at >= 2.5 m, then ground.
  const auto all = rc.CastAll({1.5, 0, 10}, {0, 0, -1}, 20);
  ASSERT_GE(all.size(), 3u);
  EXPECT_EQ(all.back().shape, -1);
  EXPECT_NEAR(all.back().range_m, 10.0, kTol);
  for (const auto& c : all) {
    if (c.shape >= 0) {
      EXPECT_GE(10.0 - c.range_m, 2.5 - kTol);
    }
  }
  EXPECT_GT(ShapeBounds(w.shapes[1]).sizes().x(), 3.9);  // the canopy is wide
}

TEST(WorldLoaderTest, BuildingWithEavesAndUpperFloor) {
  const WorldDescription w = Load(R"(
objects:
  - kind: building
    material: concrete
    xy: [0, 0]
    size: [10, 6, 3]
    upper_floor: {height_m: 3, overhang_m: 1.5}
    eaves: {overhang_m: 0.5, thickness_m: 0.2}
)");
  ASSERT_EQ(w.shapes.size(), 3u);
  const WorldRaycaster rc(w);
  // Beside the body but under the upper floor: a vertical ray sees the upper floor underside at 3 m.
  const auto hit = rc.CastFirst({5.5, 0, 1.0}, {0, 0, 1}, 20);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range_m, 2.0, kTol);
  // Under the eaves beyond the upper floor: the roof slab at 6 m.
  const auto eave = rc.CastFirst({6.8, 0, 1.0}, {0, 0, 1}, 20);
  ASSERT_TRUE(eave);
  EXPECT_NEAR(eave->range_m, 5.0, kTol);
  EXPECT_FALSE(rc.CastFirst({7.1, 0, 1.0}, {0, 0, 1}, 20));
}

TEST(WorldLoaderTest, BridgeHasDrivableClearance) {
  const WorldDescription w = Load(R"(
objects:
  - {kind: bridge, material: concrete, xy: [0, 0], length_m: 10, width_m: 3, clearance_m: 3, pillar_radius_m: 0.3,
     pillars_per_side: 2, railing_height_m: 1.0}
)");
  EXPECT_EQ(w.shapes.size(), 1u + 4u + 2u);
  const WorldRaycaster rc(w);
  // A robot-height ray along y under the deck is free; the deck is 3 m up.
  EXPECT_FALSE(rc.CastFirst({0, -10, 0.5}, {0, 1, 0}, 20));
  const auto up = rc.CastFirst({0, 0, 0.5}, {0, 0, 1}, 20);
  ASSERT_TRUE(up);
  EXPECT_NEAR(up->range_m, 2.5, kTol);
  // A ray along x at robot height hits a pillar.
  const auto pillar = rc.CastFirst({-10, 1.2, 0.5}, {1, 0, 0}, 20);
  ASSERT_TRUE(pillar);
  EXPECT_NEAR(pillar->range_m, 5.0, 1e-6);
}

TEST(WorldLoaderTest, RampTopMeetsGroundWithoutStep) {
  const WorldDescription w = Load(R"(
objects:
  - {kind: ramp, material: concrete, xy: [0, 0], length_m: 4, width_m: 2, angle_deg: 10, platform_length_m: 3}
)");
  const WorldRaycaster rc(w);
  const double tan10 = std::tan(10 * kPi / 180);
  for (double x : {0.01, 0.5, 2.0, 3.99}) {
    const auto hit = rc.CastFirst({x, 0.3, 5}, {0, 0, -1}, 10);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(5 - hit->range_m, x * tan10, 1e-9) << x;
    EXPECT_NEAR(hit->normal_world.z(), std::cos(10 * kPi / 180), 1e-9);
  }
  // Just before the foot: the flat ground.
  const auto before = rc.CastFirst({-0.01, 0.3, 5}, {0, 0, -1}, 10);
  ASSERT_TRUE(before);
  EXPECT_NEAR(before->range_m, 5.0, 1e-9);
  // The platform continues at the ramp's top height.
  const auto platform = rc.CastFirst({5.5, 0.3, 5}, {0, 0, -1}, 10);
  ASSERT_TRUE(platform);
  EXPECT_NEAR(5 - platform->range_m, 4 * tan10, 1e-9);
}

TEST(WorldLoaderTest, WallWithDoorGapsAndLintel) {
  const WorldDescription w = Load(R"(
objects:
  - {kind: wall, material: concrete, from: [0, 0], to: [10, 0], height_m: 2.5, thickness_m: 0.2,
     doors: [{at_m: 3, width_m: 1}, {at_m: 7, width_m: 1.2, height_m: 2.0}]}
)");
  EXPECT_EQ(w.shapes.size(), 4u);  // three segments and one lintel
  const WorldRaycaster rc(w);
  EXPECT_FALSE(rc.CastFirst({3, -5, 1}, {0, 1, 0}, 10));  // through the first door
  EXPECT_FALSE(rc.CastFirst({7, -5, 1}, {0, 1, 0}, 10));  // through the second door
  ASSERT_TRUE(rc.CastFirst({7, -5, 2.2}, {0, 1, 0}, 10));  // the lintel above it
  const auto hit = rc.CastFirst({5, -5, 1}, {0, 1, 0}, 10);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range_m, 4.9, 1e-9);
}

TEST(WorldLoaderTest, OfficeFurnitureAndPoster) {
  const WorldDescription w = Load(R"(
objects:
  - {kind: desk, material: concrete, xy: [0, 0], size: [1.6, 0.8, 0.75]}
  - {kind: shelf, material: concrete, xy: [3, 0], size: [0.4, 1.0, 2.0], boards: 5}
  - {kind: cabinet, material: concrete, xy: [5, 0], size: [0.5, 0.8, 1.2]}
  - {kind: poster, material: poster_a, xyz: [7, 0, 1.2], rpy_deg: [0, 0, 180], size: [0.6, 0.8]}
)");
  ASSERT_EQ(w.objects.size(), 4u);
  EXPECT_EQ(w.objects[0].num_shapes, 5);
  EXPECT_EQ(w.objects[1].num_shapes, 3 + 5);
  EXPECT_EQ(w.objects[2].num_shapes, 2);
  EXPECT_EQ(w.objects[3].num_shapes, 1);
  const WorldRaycaster rc(w);
  const auto top = rc.CastFirst({0, 0, 2}, {0, 0, -1}, 5);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->range_m, 2 - 0.75, 1e-9);
  const Eigen::AlignedBox3d poster = ShapeBounds(w.shapes.back());
  EXPECT_NEAR(poster.min().z(), 1.2, 1e-9);
  EXPECT_NEAR(poster.max().z(), 2.0, 1e-9);
  EXPECT_LT(poster.max().x(), 7.0 + 1e-9);  // yawed 180 deg: its face looks along -x, away from x = 7
}

TEST(WorldLoaderTest, ScatterIsDeterministicAndKeepsClearances) {
  const std::string yaml = R"(
seed: 4
paths:
  - {name: road, points: [[-20, 0], [20, 0]], width_m: 3}
objects:
  - {kind: building, material: concrete, xy: [10, 10], size: [6, 6, 4]}
scatter:
  - {template: tree, count: 40, region: {rectangle: [-20, -20, 20, 20]}, min_spacing_m: 3, path_clearance_m: 1,
     object_clearance_m: 1, material: bark, canopy_material: leaves, trunk_radius_m: [0.15, 0.3],
     trunk_height_m: [2.5, 3], canopy_radius_m: [1.5, 2.5]}
  - {template: pole, count: 5, seed: 9, region: {polygon: [[-20, -20], [0, -20], [-20, 0]]}, material: concrete,
     radius_m: 0.1, height_m: [3, 4], head_radius_m: 0.2}
)";
  const WorldDescription a = Load(yaml);
  const WorldDescription b = Load(yaml);
  ASSERT_EQ(a.objects.size(), 1u + 40u + 5u);
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    EXPECT_TRUE(a.shapes[i].T_world_shape.isApprox(b.shapes[i].T_world_shape, 0.0));
    EXPECT_EQ(a.shapes[i].radius_m, b.shapes[i].radius_m);
  }
  const WorldPath& road = *a.FindPath("road");
  const Eigen::AlignedBox3d building = ShapeBounds(a.shapes[0]);
  std::vector<Eigen::Vector2d> trunks;
  for (const WorldObject& o : a.objects) {
    if (o.kind != "tree" && o.kind != "pole") continue;
    const Shape& trunk = a.shapes[o.first_shape];
    const Eigen::Vector2d p = trunk.T_world_shape.translation().head<2>();
    EXPECT_GE(road.DistanceM(p) - 1.5 - trunk.radius_m, 1.0 - 1e-9);
    EXPECT_GE(Eigen::AlignedBox2d(building.min().head<2>(), building.max().head<2>()).exteriorDistance(p) - trunk.radius_m,
              1.0 - 1e-9);
    if (o.kind == "pole") {
      EXPECT_LT(p.x() + p.y(), -20 + 1e-9);  // inside the triangle
      EXPECT_EQ(o.num_shapes, 2);
    }
    if (o.kind == "tree") {
      for (const auto& q : trunks) EXPECT_GE((p - q).norm(), 3.0 - 1e-9);
      trunks.push_back(p);
    }
  }
  // A different seed moves the trees.
  std::string other = yaml;
  other.replace(other.find("seed: 4"), 7, "seed: 5");
  const WorldDescription c = Load(other);
  EXPECT_FALSE(c.shapes[1].T_world_shape.isApprox(a.shapes[1].T_world_shape, 1e-6));
}

TEST(WorldLoaderTest, ScatterThatCannotFitFailsInsteadOfHanging) {
  ExpectError(std::string(kMaterials) + R"(
scatter:
  - {template: pole, count: 50, region: {rectangle: [0, 0, 2, 2]}, min_spacing_m: 5, material: concrete}
)", "scatter[0].count");
}

TEST(WorldLoaderTest, ProceduralTerrainRespectsSlopeLimitAndFlattensPaths) {
  const std::string base = R"(
paths:
  - {name: loop, closed: true, width_m: 3, points: [[-30, -20], [30, -20], [30, 20], [-30, 20]]}
terrain:
  procedural:
    size: [100, 80]
    cell_m: 0.5
    seed: 11
    octaves: [{wavelength_m: 40, amplitude_m: 6}, {wavelength_m: 10, amplitude_m: 1}]
    max_slope_deg: 15
)";
  const WorldDescription natural = Load(base);
  EXPECT_LE(internal::MaxSlopeDeg(natural.terrain), 15.0 + 1e-3);
  EXPECT_GE(internal::MaxSlopeDeg(natural.terrain), 14.9);  // the limit was active: scaled down to it
  const WorldDescription w = Load(base + "    flatten_paths: {margin_m: 0.5, blend_m: 10, max_slope_deg: 6}\n");
  EXPECT_EQ(w.terrain.cols, 201);
  EXPECT_EQ(w.terrain.rows, 161);
  EXPECT_DOUBLE_EQ(w.terrain.origin_x_m, -50.0);
  const auto [lo, hi] = std::minmax_element(w.terrain.heights_m.begin(), w.terrain.heights_m.end());
  EXPECT_GT(*hi - *lo, 2.0);  // it is not flat
  // Along the path: gentle, and no cross slope.
  const WorldPath& loop = *w.FindPath("loop");
  double max_along = 0, max_cross = 0;
  for (double s = 0; s < loop.LengthM(); s += 0.5) {
    const Eigen::Vector2d p = loop.PointAt(s), q = loop.PointAt(s + 0.5);
    const Eigen::Vector2d t = (q - p).normalized(), n(-t.y(), t.x());
    max_along = std::max(max_along, std::abs(w.terrain.HeightAt(q.x(), q.y()) - w.terrain.HeightAt(p.x(), p.y())) / 0.5);
    const Eigen::Vector2d l = p + n * 1.0, r = p - n * 1.0;
    double to_corner = 1e9;
    for (const auto& v : loop.points_m) to_corner = std::min(to_corner, (p - v).norm());
    if (to_corner > 3.0) {
      max_cross = std::max(max_cross, std::abs(w.terrain.HeightAt(l.x(), l.y()) - w.terrain.HeightAt(r.x(), r.y())) / 2.0);
    }
  }
  EXPECT_LE(std::atan(max_along) * 180 / kPi, 7.0);
  EXPECT_LE(std::atan(max_cross) * 180 / kPi, 2.0);
}

TEST(WorldLoaderTest, HeightmapPngRowsAreNorthUp) {
  const test_support::ScopedTempDir tmp;
  const std::filesystem::path& dir = tmp.path();
  cv::Mat image(3, 4, CV_16U, cv::Scalar(0));
  image.at<uint16_t>(0, 3) = 65535;  // top-right pixel = north-east corner
  ASSERT_TRUE(cv::imwrite((dir / "hm.png").string(), image));
  const std::string yaml = "terrain:\n  heightmap: {file: hm.png, cell_m: 2, z_min_m: -1, z_max_m: 4, origin: [0, 0]}\n";
  const WorldDescription w = LoadWorldFromString(yaml, (dir / "w.yaml").string());
  EXPECT_EQ(w.terrain.cols, 4);
  EXPECT_EQ(w.terrain.rows, 3);
  EXPECT_NEAR(w.terrain.HeightAt(6, 4), 4.0, 1e-6);
  EXPECT_NEAR(w.terrain.HeightAt(0, 0), -1.0, 1e-6);
}

// A base world and a world that includes it, written to a fresh folder.
class WorldIncludeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = tmp_.path();
    std::filesystem::create_directories(dir_ / "base");
    Write("base/room.yaml", R"(name: room
seed: 9
lighting: {ambient: [0.5, 0.5, 0.5], sun_color: [1, 0, 0]}
materials:
  - {name: wood, color: [0.6, 0.4, 0.2]}
terrain: {flat: {size: [20, 20], cell_m: 1}}
paths:
  - {name: loop, width_m: 1, closed: true, points: [[1, 1], [5, 1], [5, 5]]}
objects:
  - {kind: box, material: wood, xyz: [3, 3, 0], size: [1, 1, 1]}
  - {kind: sphere, material: wood, xyz: [6, 3, 1], radius_m: 0.5}
)");
  }
  std::filesystem::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  test_support::ScopedTempDir tmp_;
  std::filesystem::path dir_;
};

TEST_F(WorldIncludeTest, AddsToTheIncludedWorld) {
  const auto file = Write("cluttered.yaml", R"(include: base/room.yaml
lighting: {ambient: [0.1, 0.1, 0.1]}
materials:
  - {name: cloth, color: [0.2, 0.2, 0.3]}
paths:
  - {name: query, width_m: 1, points: [[1, 2], [4, 2]]}
objects:
  - {kind: box, material: cloth, xyz: [8, 8, 0], size: [0.5, 0.5, 1.8]}
  - {kind: box, material: wood, xyz: [9, 8, 0], size: [0.5, 0.5, 1.0]}
)");
  const WorldDescription room = LoadWorld(dir_ / "base/room.yaml");
  const WorldDescription w = LoadWorld(file);
  EXPECT_EQ(w.name, "cluttered");
  EXPECT_EQ(w.seed, 9u);
  EXPECT_EQ(w.terrain.heights_m, room.terrain.heights_m);
  // Lighting: the keys given here over the included world's.
  EXPECT_TRUE(w.lighting.ambient.isApprox(Eigen::Vector3d(0.1, 0.1, 0.1)));
  EXPECT_TRUE(w.lighting.sun_color.isApprox(Eigen::Vector3d(1, 0, 0)));
  // Materials, paths and objects: the included world's first, unchanged, then these.
  ASSERT_EQ(w.materials.size(), room.materials.size() + 1);
  EXPECT_EQ(w.materials.back().name, "cloth");
  EXPECT_GE(w.FindMaterial("wood"), 1);
  ASSERT_EQ(w.paths.size(), 2u);
  EXPECT_EQ(w.paths[0].name, "loop");
  ASSERT_EQ(w.objects.size(), room.objects.size() + 2);
  ASSERT_EQ(w.shapes.size(), room.shapes.size() + 2);
  for (std::size_t i = 0; i < room.shapes.size(); ++i)
    EXPECT_TRUE(w.shapes[i].T_world_shape.matrix() == room.shapes[i].T_world_shape.matrix()) << i;
  EXPECT_EQ(w.shapes.back().material, w.FindMaterial("wood"));  // the included world's material by name
  // Default names stay unique across the two files.
  for (std::size_t i = 0; i < w.objects.size(); ++i)
    for (std::size_t j = i + 1; j < w.objects.size(); ++j) EXPECT_NE(w.objects[i].name, w.objects[j].name);
  ASSERT_EQ(w.source_files.size(), 2u);
  EXPECT_EQ(w.source_files[0], file);
  EXPECT_EQ(w.source_files[1].filename(), "room.yaml");
  EXPECT_EQ(WorldSourceFiles(file), w.source_files);
}

TEST_F(WorldIncludeTest, BadIncludesNameTheirFileLineAndKey) {
  struct Case {
    std::string name, text, key;
    int line;
  };
  const Case cases[] = {
      {"missing.yaml", "name: m\ninclude: base/nope.yaml\n", "include", 2},
      {"self.yaml", "include: self.yaml\n", "include", 1},
      {"terrain.yaml", "include: base/room.yaml\nterrain: {flat: {size: [5, 5]}}\n", "terrain", 2},
      {"seed.yaml", "include: base/room.yaml\nseed: 3\n", "seed", 2},
      {"dup.yaml", "include: base/room.yaml\nmaterials:\n  - {name: wood}\n", "materials[0].name", 3},
      {"badobj.yaml", "include: base/room.yaml\nobjects:\n  - {kind: box, material: steel, xyz: [0, 0, 0], size: [1, 1, 1]}\n",
       "objects[0].material", 3},
  };
  for (const Case& c : cases) {
    const auto file = Write(c.name, c.text);
    try {
      LoadWorld(file);
      ADD_FAILURE() << c.name << " loaded";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file.string()) << e.what();
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
  }
  // A cycle through two files is caught where it closes, and names the chain.
  Write("a.yaml", "include: b.yaml\n");
  const auto b = Write("b.yaml", "include: a.yaml\n");
  try {
    LoadWorld(dir_ / "a.yaml");
    ADD_FAILURE() << "cycle loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), b.string()) << e.what();
    EXPECT_EQ(e.key(), "include");
    EXPECT_NE(std::string(e.what()).find("a.yaml -> b.yaml -> a.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(WorldSourceFiles(dir_ / "a.yaml"), InputError);
  // An error inside the included world names that file.
  Write("base/broken.yaml", "objects:\n  - {kind: teapot}\n");
  const auto outer = Write("outer.yaml", "include: base/broken.yaml\n");
  try {
    LoadWorld(outer);
    ADD_FAILURE() << "broken include loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::filesystem::path(e.file()).filename(), "broken.yaml") << e.what();
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(WorldLoaderTest, WallWindowsFramesAndSkirting) {
  const WorldDescription w = Load(R"(
objects:
  - {kind: wall, material: concrete, from: [0, 0], to: [10, 0], height_m: 2.8, thickness_m: 0.2,
     skirting: {material: bark, height_m: 0.1},
     windows: [{at_m: 3, width_m: 1.4, sill_m: 0.9, top_m: 2.2, frame_material: bark, pane_material: poster_a}],
     doors: [{at_m: 7, width_m: 1.0, height_m: 2.1, frame_material: bark}]}
)");
  const WorldRaycaster rc(w);
  // Under the sill and above the window top: wall; between: the pane in the wall's middle plane.
  ASSERT_TRUE(rc.CastFirst({3, -5, 0.5}, {0, 1, 0}, 10));
  EXPECT_NEAR(rc.CastFirst({3, -5, 0.5}, {0, 1, 0}, 10)->range_m, 4.9, 1e-9);
  ASSERT_TRUE(rc.CastFirst({3, -5, 2.5}, {0, 1, 0}, 10));
  const auto pane = rc.CastFirst({3.2, -5, 1.5}, {0, 1, 0}, 10);
  ASSERT_TRUE(pane);
  EXPECT_NEAR(pane->range_m, 5 - 0.006, 1e-9);
  // Through the door, nothing; its jambs stand 2 cm proud of the wall.
  EXPECT_FALSE(rc.CastFirst({7, -5, 1}, {0, 1, 0}, 10));
  const auto jamb = rc.CastFirst({6.52, -5, 1}, {0, 1, 0}, 10);
  ASSERT_TRUE(jamb);
  EXPECT_NEAR(jamb->range_m, 5 - 0.12, 1e-9);
  // Skirting along the wall face at floor level, not across the doorway.
  const auto skirting = rc.CastFirst({1, -5, 0.05}, {0, 1, 0}, 10);
  ASSERT_TRUE(skirting);
  EXPECT_NEAR(skirting->range_m, 4.9 - 0.015, 1e-9);
  EXPECT_FALSE(rc.CastFirst({7, -5, 0.05}, {0, 1, 0}, 10));
}

TEST(WorldLoaderTest, CeilingLightsBecomeLampsByState) {
  const WorldDescription w = LoadWorldFromString(R"(
materials:
  - {name: concrete, color: [0.6, 0.6, 0.6], texture: concrete}
  - {name: panel, color: [1, 1, 1], emissive: [2, 2, 2]}
objects:
  - {kind: ceiling_light, material: concrete, panel_material: panel, xyz: [1, 2, 2.8], size: [1.2, 0.6], intensity: 4, room: [0, 0, 5, 5]}
  - {kind: ceiling_light, material: concrete, panel_material: panel, xyz: [3, 2, 2.8], size: [1.2, 0.6], state: dimmed}
  - {kind: ceiling_light, material: concrete, panel_material: panel, xyz: [5, 2, 2.8], size: [1.2, 0.6], state: off}
)", "t.yaml");
  ASSERT_EQ(w.lighting.lamps.size(), 2u);  // the one that is off gives no light
  const Lamp& a = w.lighting.lamps[0];
  EXPECT_NEAR(a.position_m.z(), 2.7, 1e-9);
  EXPECT_NEAR(a.color.x(), 4.0, 1e-9);
  EXPECT_TRUE(a.bounds.contains(Eigen::Vector3d(4, 4, 1)));
  EXPECT_FALSE(a.bounds.contains(Eigen::Vector3d(6, 4, 1)));
  EXPECT_TRUE(w.lighting.lamps[1].bounds.isEmpty());
  EXPECT_NEAR(w.lighting.lamps[1].color.x(), 0.3 * 3.0, 1e-9);
  // Dimmed and off panels glow less: their own derived materials.
  const int dim = w.FindMaterial("panel@30"), off = w.FindMaterial("panel@0");
  ASSERT_GE(dim, 0);
  ASSERT_GE(off, 0);
  EXPECT_NEAR(w.materials[dim].emissive_rgb.x(), 0.6, 1e-9);
  EXPECT_NEAR(w.materials[off].emissive_rgb.x(), 0.0, 1e-9);
}

TEST(WorldLoaderTest, OfficeCompositesStandOnTheFloorAndFillShelves) {
  const WorldDescription w = Load(R"(
objects:
  - {kind: workstation, material: concrete, xy: [0, 0], size: [1.6, 0.8, 0.75], screen_material: poster_a,
     chair_material: bark, monitors: 2, pedestal: true}
  - {kind: shelf, material: concrete, xy: [3, 0], size: [0.4, 1.2, 2.0], boards: 5, book_materials: [poster_a]}
  - {kind: plant, material: bark, foliage_material: leaves, xy: [5, 0], height_m: 1.2}
  - {kind: person, material: bark, xy: [7, 0], height_m: 1.8}
  - {kind: coat_stand, material: concrete, coat_material: bark, xy: [9, 0]}
  - {kind: printer, material: concrete, xy: [11, 0], size: [0.5, 0.5, 0.9]}
  - {kind: fire_extinguisher, material: bark, xy: [13, 0]}
  - {kind: whiteboard, material: concrete, board_material: poster_a, xyz: [15, 0, 0.9], size: [1.8, 1.1]}
  - {kind: chair, material: bark, xy: [17, 0]}
)");
  ASSERT_EQ(w.objects.size(), 9u);
  for (const WorldObject& o : w.objects) {
    Eigen::AlignedBox3d b;
    for (int i = 0; i < o.num_shapes; ++i) b.extend(ShapeBounds(w.shapes[o.first_shape + i]));
    SCOPED_TRACE(o.kind);
    EXPECT_GT(o.num_shapes, 2);
    if (o.kind != "whiteboard") {
      EXPECT_NEAR(b.min().z(), 0.0, 0.03);  // standing on the floor
    }
  }
  // The person is as tall as asked; the shelf holds books (shapes beyond its 3 sides and 5 boards).
  Eigen::AlignedBox3d person;
  for (int i = 0; i < w.objects[3].num_shapes; ++i) person.extend(ShapeBounds(w.shapes[w.objects[3].first_shape + i]));
  EXPECT_NEAR(person.max().z(), 1.8 * (1.65 + 0.1) / 1.75, 1e-6);
  EXPECT_GT(w.objects[1].num_shapes, 3 + 5);
  // Same file, same books: the rows come from the world seed.
  const WorldDescription again = Load(R"(
objects:
  - {kind: workstation, material: concrete, xy: [0, 0], size: [1.6, 0.8, 0.75], screen_material: poster_a,
     chair_material: bark, monitors: 2, pedestal: true}
  - {kind: shelf, material: concrete, xy: [3, 0], size: [0.4, 1.2, 2.0], boards: 5, book_materials: [poster_a]}
)");
  ASSERT_EQ(again.objects[1].num_shapes, w.objects[1].num_shapes);
  for (int i = 0; i < w.objects[1].num_shapes; ++i) {
    EXPECT_TRUE(ShapeBounds(again.shapes[again.objects[1].first_shape + i])
                    .isApprox(ShapeBounds(w.shapes[w.objects[1].first_shape + i])));
  }
}

TEST(WorldLoaderTest, TimeOfDaySetsTheSun) {
  const WorldDescription noon = Load("lighting: {time_of_day_h: 12, latitude_deg: 48}\n");
  EXPECT_NEAR(noon.lighting.sun_direction.x(), 0.0, 1e-12);
  EXPECT_GT(noon.lighting.sun_direction.y(), 0.0);  // from the south, travelling north
  EXPECT_NEAR(std::asin(-noon.lighting.sun_direction.z()), (90.0 - 48.0) * kPi / 180.0, 1e-9);
  const WorldDescription evening = Load("lighting: {time_of_day_h: 17}\n");
  EXPECT_GT(evening.lighting.sun_direction.x(), 0.0);  // in the west, so the light travels east
  EXPECT_LT(evening.lighting.sun_color.z(), noon.lighting.sun_color.z());  // warmer, low sun
  EXPECT_LT(-evening.lighting.sun_direction.z(), 0.25);
  ExpectError("lighting: {time_of_day_h: 12, sun_direction: [0, 0, -1]}\n", "lighting.time_of_day_h", 1);
  ExpectError("lighting: {latitude_deg: 12}\n", "lighting.latitude_deg", 1);
  ExpectError("lighting: {time_of_day_h: 23}\n", "lighting.time_of_day_h", 1);
}

TEST(WorldLoaderTest, EmissiveMaterialsAndLampLevel) {
  const WorldDescription w = LoadWorldFromString(R"(
lighting: {lamp_level: 0.5}
materials:
  - {name: view, texture: window_view, emissive: [0.8, 0.8, 0.8], emission: daylight, casts_shadow: false}
)", "t.yaml");
  const Material& m = w.materials[w.FindMaterial("view")];
  EXPECT_TRUE(m.emissive_daylight);
  EXPECT_FALSE(m.casts_shadow);
  EXPECT_EQ(m.texture, TextureKind::kWindowView);
  EXPECT_NEAR(w.lighting.lamp_level, 0.5, 1e-12);
}

TEST(WorldLoaderTest, ErrorsNameFileLineAndKey) {
  ExpectError("terrain: {flat: {size: [10, 10]}}\nbogus: 1\n", "bogus", 2);
  ExpectError("objects:\n  - {kind: box, material: nope, xyz: [0, 0, 0], size: [1, 1, 1]}\n", "objects[0].material", 2);
  ExpectError("objects:\n  - {kind: teapot, xyz: [0, 0, 0]}\n", "objects[0].kind", 2);
  ExpectError("objects:\n  - {kind: box, material: default, xyz: [0, 0, 0], size: [1, -1, 1]}\n", "objects[0].size", 2);
  ExpectError("objects:\n  - kind: sphere\n    material: default\n    xyz: [0, 0, 0]\n    radius_m: big\n",
              "objects[0].radius_m", 5);
  ExpectError("terrain:\n  heightmap: {file: missing.png, cell_m: 1, z_max_m: 2}\n", "terrain.heightmap.file", 2);
  ExpectError("terrain:\n  flat: {size: [10, 10], cell_m: 0}\n", "terrain.flat.cell_m", 2);
  ExpectError("materials:\n  - {name: a, texture: plaid}\n", "materials[0].texture", 2);
  ExpectError("paths:\n  - {name: p, points: [[0, 0]]}\n", "paths[0].points", 2);
  ExpectError("objects:\n  - {kind: box, material: default, xyz: [0, 0, 0], size: [1, 1, 1], colour: red}\n",
              "objects[0].colour", 2);
  ExpectError("objects:\n  - {kind: wall, material: default, from: [0, 0], to: [4, 0], height_m: 2,\n"
              "     doors: [{at_m: 3.8, width_m: 1}]}\n", "objects[0].doors[0].at_m", 3);
  // Office additions: windows, skirting, lamps, composites, materials.
  ExpectError("objects:\n  - {kind: wall, material: default, from: [0, 0], to: [4, 0], height_m: 2,\n"
              "     windows: [{at_m: 2, width_m: 1, sill_m: 0.9, top_m: 2.5}]}\n", "objects[0].windows[0].top_m", 3);
  ExpectError("objects:\n  - {kind: wall, material: default, from: [0, 0], to: [4, 0], height_m: 3,\n"
              "     windows: [{at_m: 2, width_m: 1, sill: 0.9}]}\n", "objects[0].windows[0].sill", 3);
  ExpectError("objects:\n  - {kind: wall, material: default, from: [0, 0], to: [4, 0], height_m: 3,\n"
              "     doors: [{at_m: 1, width_m: 1}], windows: [{at_m: 1.2, width_m: 1}]}\n",
              "objects[0].windows[0].at_m", 3);
  ExpectError("objects:\n  - {kind: wall, material: default, from: [0, 0], to: [4, 0], height_m: 2,\n"
              "     skirting: {material: default, colour: 1}}\n", "objects[0].skirting.colour", 3);
  ExpectError("objects:\n  - {kind: ceiling_light, material: default, panel_material: default, xyz: [0, 0, 2.8],\n"
              "     size: [1, 1], state: flickering}\n", "objects[0].state", 3);
  ExpectError("objects:\n  - {kind: ceiling_light, material: default, panel_material: default, xyz: [0, 0, 2.8],\n"
              "     size: [1, 1], room: [5, 0, 1, 1]}\n", "objects[0].room", 3);
  ExpectError("objects:\n  - {kind: workstation, material: default, xy: [0, 0], size: [1, 1, 1], monitors: 7}\n",
              "objects[0].monitors", 2);
  ExpectError("objects:\n  - {kind: shelf, material: default, xy: [0, 0], size: [0.4, 1, 2], book_materials: [nope]}\n",
              "objects[0].book_materials[0]", 2);
  ExpectError("objects:\n  - {kind: plant, material: default, xy: [0, 0]}\n", "objects[0].foliage_material", 2);
  ExpectError("objects:\n  - {kind: person, material: default, xy: [0, 0], height_m: -1}\n", "objects[0].height_m", 2);
  ExpectError("materials:\n  - {name: a, emission: sunlight}\n", "materials[0].emission", 2);
  ExpectError("materials:\n  - {name: a, emissive: [1, 1, 20]}\n", "materials[0].emissive", 2);
  ExpectError("lighting: {lamp_level: 2}\n", "lighting.lamp_level", 1);
}

}  // namespace
}  // namespace simloc::sim
