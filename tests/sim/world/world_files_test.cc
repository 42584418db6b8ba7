// Tests for the shipped worlds (worlds/*.yaml): each loads, has what scenarios and map tests rely on, and its
// named routes are drivable (clearance from every obstacle, gentle slopes); plus the bad-world corpus in
// tests/data/bad_worlds/, each file of which must fail with file, line and key named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <typeinfo>

#include "localizer/common/input_error.h"
#include "sim/world/internal/world_terrain.h"
#include "sim/world/world_loader.h"
#include "sim/world/world_raycaster.h"

namespace simloc::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRobotHalfWidthM = 0.25;
constexpr double kRobotHeightM = 1.5;  // obstacles below this over the local ground block the robot

const std::filesystem::path kWorlds = std::filesystem::path(SIMLOC_DATA_DIR) / "worlds";

WorldDescription LoadShipped(const std::string& name) { return LoadWorld(kWorlds / (name + ".yaml")); }

int CountKind(const WorldDescription& w, const std::string& kind) {
  int n = 0;
  for (const WorldObject& o : w.objects) n += o.kind == kind;
  return n;
}

struct Clearance {
  double min_m = 1e9;  // smallest obstacle distance from the route centre line found
  Eigen::Vector2d where = Eigen::Vector2d::Zero();
  int shape = -1;
};

// Samples the route every 0.25 m and casts horizontal rays in 72 directions at three heights over the ground,
// plus a vertical ray, looking for shape crossings (terrain hits are ignored) within `radius_m`.
Clearance RouteClearance(const WorldDescription& w, const WorldPath& path, double radius_m) {
  const WorldRaycaster rc(w);
  Clearance c;
  for (double s = 0; s < path.LengthM(); s += 0.25) {
    const Eigen::Vector2d p = path.PointAt(s);
    const double ground = w.terrain.HeightAt(p.x(), p.y());
    for (double h : {0.15, 0.6, 1.2}) {
      for (int k = 0; k < 72; ++k) {
        const double a = 2 * kPi * k / 72;
        const Eigen::Vector3d o(p.x(), p.y(), ground + h), d(std::cos(a), std::sin(a), 0);
        for (const RayCrossing& x : rc.CastAll(o, d, radius_m)) {
          if (x.shape >= 0 && x.range_m < c.min_m) c = {x.range_m, p, x.shape};
        }
      }
    }
    for (const RayCrossing& x : rc.CastAll({p.x(), p.y(), ground + 0.02}, {0, 0, 1}, kRobotHeightM)) {
      if (x.shape >= 0) c = {0.0, p, x.shape};
    }
  }
  return c;
}

// Conservative cross-check without rays: distance from the route centre line to the xy bounds of every shape
// that reaches into the robot's height band there (bounds are never farther than the shape).
double BoundsClearance(const WorldDescription& w, const WorldPath& path) {
  double min_m = 1e9;
  for (double s = 0; s < path.LengthM(); s += 0.25) {
    const Eigen::Vector2d p = path.PointAt(s);
    const double ground = w.terrain.HeightAt(p.x(), p.y());
    for (const Shape& shape : w.shapes) {
      const Eigen::AlignedBox3d b = ShapeBounds(shape);
      if (b.min().z() > ground + kRobotHeightM || b.max().z() < ground) continue;
      min_m = std::min(min_m, Eigen::AlignedBox2d(b.min().head<2>(), b.max().head<2>()).exteriorDistance(p));
    }
  }
  return min_m;
}

double MaxRouteSlopeDeg(const WorldDescription& w, const WorldPath& path) {
  double max_slope = 0;
  constexpr double kStep = 0.5;
  for (double s = 0; s < path.LengthM(); s += kStep) {
    const Eigen::Vector2d a = path.PointAt(s), b = path.PointAt(s + kStep);
    const double dz = w.terrain.HeightAt(b.x(), b.y()) - w.terrain.HeightAt(a.x(), a.y());
    max_slope = std::max(max_slope, std::atan2(std::abs(dz), (b - a).norm()) * 180 / kPi);
  }
  return max_slope;
}

TEST(WorldFilesTest, EveryShippedWorldLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kWorlds)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const WorldDescription w = LoadWorld(entry.path());
    EXPECT_EQ(w.name, entry.path().stem().string());
    EXPECT_GE(w.terrain.cols, 2);
    EXPECT_FALSE(w.shapes.empty());
    for (const Shape& s : w.shapes) {
      EXPECT_GE(s.material, 0);
      EXPECT_LT(s.material, static_cast<int>(w.materials.size()));
      EXPECT_GE(s.object, 0);
    }
    ++count;
  }
  EXPECT_GE(count, 6);
}

TEST(WorldFilesTest, SmallWorlds) {
  const WorldDescription flat = LoadShipped("flat_box");
  EXPECT_EQ(flat.shapes.size(), 1u);
  EXPECT_EQ(*std::max_element(flat.terrain.heights_m.begin(), flat.terrain.heights_m.end()), 0.0f);

  const WorldDescription overhang = LoadShipped("overhang");
  const WorldRaycaster orc(overhang);
  const auto under = orc.CastAll({6, 0, 5}, {0, 0, -1}, 10);  // roof top, roof bottom, ground
  ASSERT_EQ(under.size(), 3u);
  EXPECT_NEAR(5 - under[1].range_m, 2.5, 1e-9);
  EXPECT_EQ(under[2].shape, -1);

  const WorldDescription bridge = LoadShipped("bridge");
  ASSERT_NE(bridge.FindPath("road"), nullptr);
  EXPECT_EQ(CountKind(bridge, "bridge"), 1);
  const WorldRaycaster brc(bridge);
  const auto deck = brc.CastAll({0, 0, 10}, {0, 0, -1}, 20);
  ASSERT_GE(deck.size(), 3u);
  EXPECT_GE(deck[1].range_m, 0.0);
  EXPECT_NEAR(10 - deck[1].range_m, 3.5, 1e-9);  // deck underside 3.5 m above the road
  EXPECT_GE(RouteClearance(bridge, *bridge.FindPath("road"), 1.25).min_m, 1.25);

  const WorldDescription ramp = LoadShipped("ramp");
  const WorldRaycaster rrc(ramp);
  const auto top = rrc.CastFirst({10, 0, 5}, {0, 0, -1}, 10);
  ASSERT_TRUE(top);
  EXPECT_NEAR(5 - top->range_m, 6 * std::tan(10 * kPi / 180), 1e-9);  // the platform
  const auto wall = rrc.CastFirst({15, 0, 0.5}, {1, 0, 0}, 10);
  ASSERT_TRUE(wall);
  EXPECT_NEAR(wall->range_m, 4.85, 1e-9);
}

TEST(WorldFilesTest, OfficeRoomFurnitureAndTour) {
  const WorldDescription w = LoadShipped("office");
  // The room: 15.3 x 9.5 m inside the walls.
  const WorldRaycaster rc(w);
  const auto east = rc.CastFirst({5, 4.75, 1.0}, {1, 0, 0}, 30);
  const auto west = rc.CastFirst({5, 4.75, 1.0}, {-1, 0, 0}, 30);
  ASSERT_TRUE(east && west);
  EXPECT_GT(CountKind(w, "desk") + CountKind(w, "workstation"), 3);
  EXPECT_GE(CountKind(w, "shelf"), 3);
  // An office a camera recognises: ceiling lights (one off, so fewer lamps than fittings), windows with panes
  // that let the sun in, and the furniture kinds of issue 16.
  EXPECT_EQ(CountKind(w, "ceiling_light"), 8);
  EXPECT_EQ(w.lighting.lamps.size(), 7u);
  for (const char* kind : {"workstation", "chair", "plant", "coat_stand", "printer", "fire_extinguisher", "whiteboard"}) {
    EXPECT_GE(CountKind(w, kind), 1) << kind;
  }
  const auto up = rc.CastFirst({5, 4.75, 1.0}, {0, 0, 1}, 30);
  ASSERT_TRUE(up);  // the ceiling (or a lamp under it)
  EXPECT_LT(up->range_m, 1.81);
  EXPECT_FALSE(w.materials[w.FindMaterial("view_south")].casts_shadow);
  EXPECT_GE(CountKind(w, "cabinet"), 3);
  EXPECT_GE(CountKind(w, "poster"), 2);
  // The same poster material twice.
  std::map<int, int> poster_materials;
  for (const WorldObject& o : w.objects) {
    if (o.kind == "poster") ++poster_materials[w.shapes[o.first_shape].material];
  }
  int repeated = 0;
  for (const auto& [m, n] : poster_materials) repeated += n >= 2;
  EXPECT_GE(repeated, 1);
  for (const char* m : {"carpet", "wall", "wood"}) EXPECT_GE(w.FindMaterial(m), 0) << m;
  EXPECT_EQ(w.materials[w.FindMaterial("carpet")].texture, TextureKind::kCarpetTiles);
  EXPECT_EQ(w.materials[w.FindMaterial("wall")].texture, TextureKind::kPaintedWall);
  EXPECT_EQ(w.materials[w.FindMaterial("wood")].texture, TextureKind::kWood);
  // Interior width: from the west wall face at x = 0 to the east wall face at 15.3 (through the partition
  // doorway the ray at y = 4.75 stops at the partition, so measure along the tour's doorway row instead, under
  // the west whiteboard and over the skirting).
  const auto row_e = rc.CastFirst({1.0, 2.0, 0.5}, {1, 0, 0}, 30);
  const auto row_w = rc.CastFirst({1.0, 2.0, 0.5}, {-1, 0, 0}, 30);
  ASSERT_TRUE(row_e && row_w);
  EXPECT_NEAR(row_e->range_m + row_w->range_m, 15.3, 1e-9);
  const auto col_n = rc.CastFirst({2.0, 2.0, 2.5}, {0, 1, 0}, 30);
  const auto col_s = rc.CastFirst({2.0, 2.0, 2.5}, {0, -1, 0}, 30);
  ASSERT_TRUE(col_n && col_s);
  EXPECT_NEAR(col_n->range_m + col_s->range_m, 9.5, 1e-9);

  const WorldPath* tour = w.FindPath("office_tour");
  ASSERT_NE(tour, nullptr);
  EXPECT_TRUE(tour->closed);
  const Clearance c = RouteClearance(w, *tour, 2.0);
  std::cout << "office: office_tour " << tour->LengthM() << " m, nearest obstacle " << c.min_m << " m from its centre line\n";
  EXPECT_GE(BoundsClearance(w, *tour), 0.8 + kRobotHalfWidthM);
  EXPECT_GE(c.min_m, 0.8 + kRobotHalfWidthM) << "at " << c.where.transpose() << " shape " << c.shape << " ("
                                             << w.objects[w.shapes[std::max(0, c.shape)].object].name << ")";
}

TEST(WorldFilesTest, CampusSizeContentAndMainLoop) {
  const WorldDescription w = LoadShipped("campus");
  const double size_x = w.terrain.max_x_m() - w.terrain.origin_x_m, size_y = w.terrain.max_y_m() - w.terrain.origin_y_m;
  EXPECT_NEAR(size_x, 195, 2);
  EXPECT_NEAR(size_y, 146, 2);
  const double slope = internal::MaxSlopeDeg(w.terrain);
  EXPECT_GT(slope, 10.0);  // rolling, not flat
  EXPECT_LT(slope, 25.0);  // path shoulders may be a little steeper than the 15 deg relief
  const auto [lo, hi] = std::minmax_element(w.terrain.heights_m.begin(), w.terrain.heights_m.end());
  EXPECT_GT(*hi - *lo, 4.0);
  EXPECT_GE(CountKind(w, "building"), 20);
  EXPECT_GE(CountKind(w, "tree"), 100);
  EXPECT_GE(CountKind(w, "pole"), 5);
  EXPECT_GE(CountKind(w, "wall"), 2);
  EXPECT_EQ(CountKind(w, "bridge"), 1);
  int with_eaves = 0;
  for (const WorldObject& o : w.objects) {
    if (o.kind != "building") continue;
    const Eigen::AlignedBox3d body = ShapeBounds(w.shapes[o.first_shape]);
    const Eigen::AlignedBox3d top = ShapeBounds(w.shapes[o.first_shape + o.num_shapes - 1]);
    with_eaves += o.num_shapes > 1 && top.sizes().x() > body.sizes().x() + 0.5;
  }
  EXPECT_GE(with_eaves, 5);

  const WorldPath* loop = w.FindPath("main_loop");
  ASSERT_NE(loop, nullptr);
  EXPECT_TRUE(loop->closed);
  EXPECT_NEAR(loop->LengthM(), 284, 3);
  const double route_slope = MaxRouteSlopeDeg(w, *loop);
  EXPECT_LE(route_slope, 10.0);
  const Clearance c = RouteClearance(w, *loop, 3.0);
  EXPECT_GE(BoundsClearance(w, *loop), 1.0 + kRobotHalfWidthM);
  std::cout << "campus: terrain max slope " << slope << " deg, main_loop " << loop->LengthM() << " m, max slope along it "
            << route_slope << " deg, nearest obstacle " << c.min_m << " m from its centre line\n";
  EXPECT_GE(c.min_m, 1.0 + kRobotHalfWidthM) << "at " << c.where.transpose() << " shape " << c.shape << " ("
                                             << w.objects[w.shapes[std::max(0, c.shape)].object].name << ")";

  // The bridge deck is over the loop with a drivable underpass.
  const WorldObject& bridge = *std::find_if(w.objects.begin(), w.objects.end(), [](const WorldObject& o) { return o.kind == "bridge"; });
  const Eigen::Vector3d deck = w.shapes[bridge.first_shape].T_world_shape.translation();
  EXPECT_LT(loop->DistanceM(deck.head<2>()), 1.0);
  const WorldRaycaster rc(w);
  const double road = w.terrain.HeightAt(deck.x(), deck.y());
  const auto up = rc.CastFirst({deck.x(), deck.y(), road + 0.1}, {0, 0, 1}, 20);
  ASSERT_TRUE(up);
  EXPECT_GT(up->range_m + 0.1, 3.0);
  // Canopies overhang the loop somewhere: vertical rays from the route centre line hit foliage.
  int covered = 0;
  for (double s = 0; s < loop->LengthM(); s += 1.0) {
    const Eigen::Vector2d p = loop->PointAt(s);
    const auto hit = rc.CastFirst({p.x(), p.y(), w.terrain.HeightAt(p.x(), p.y()) + 0.5}, {0, 0, 1}, 20);
    covered += hit && w.objects[w.shapes[hit->shape].object].kind == "tree";
  }
  EXPECT_GE(covered, 10);
}

// office_cluttered is the office by `include:` plus occluders: every office shape, unchanged, comes first.
TEST(WorldFilesTest, ClutteredOfficeIsTheOfficePlusOccluders) {
  const WorldDescription office = LoadShipped("office"), cluttered = LoadShipped("office_cluttered");
  EXPECT_EQ(cluttered.name, "office_cluttered");
  ASSERT_EQ(cluttered.objects.size(), office.objects.size() + 5);
  ASSERT_GT(cluttered.shapes.size(), office.shapes.size());
  for (std::size_t i = 0; i < office.shapes.size(); ++i) {
    EXPECT_TRUE(cluttered.shapes[i].T_world_shape.matrix() == office.shapes[i].T_world_shape.matrix()) << i;
    EXPECT_EQ(cluttered.materials[cluttered.shapes[i].material].name, office.materials[office.shapes[i].material].name);
  }
  EXPECT_EQ(cluttered.paths.size(), office.paths.size());
  EXPECT_LT(cluttered.lighting.ambient.norm(), office.lighting.ambient.norm());  // the bad light
}

TEST(WorldFilesTest, LoadingIsDeterministic) {
  const WorldDescription a = LoadShipped("campus"), b = LoadShipped("campus");
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  EXPECT_EQ(a.terrain.heights_m, b.terrain.heights_m);
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    EXPECT_TRUE(a.shapes[i].T_world_shape.matrix() == b.shapes[i].T_world_shape.matrix()) << i;
  }
}

// Each bad world names, in its first line, the key the error must name: "# expect-key: KEY".
TEST(WorldFilesTest, BadWorldCorpus) {
  const std::filesystem::path dir = std::filesystem::path(SIMLOC_DATA_DIR) / "tests/data/bad_worlds";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    const std::string tag = "# expect-key: ";
    ASSERT_EQ(first.rfind(tag, 0), 0u) << "first line must be '" << tag << "KEY'";
    const std::string expected_key = first.substr(tag.size());
    try {
      LoadWorld(entry.path());
      ADD_FAILURE() << "loaded without error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), entry.path().string());
      EXPECT_GT(e.line(), 0) << e.what();
      if (expected_key != "-") {
        EXPECT_EQ(e.key(), expected_key) << e.what();
      }
    }
    ++count;
  }
  EXPECT_GE(count, 7);
}

// Damaged copies of a real world file (values replaced by wrong ones, lines dropped) either load or throw
// InputError: never another exception, a crash or a hang.
TEST(WorldFilesTest, DamagedWorldsFailCleanly) {
  std::ifstream in(kWorlds / "office.yaml");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const std::vector<std::string> replacements = {"-1", "0", "1e9", "abc", "[1, 2]", "{a: 1}", "", "nan", "true", "[]"};
  std::mt19937_64 rng(42);
  int input_errors = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::string> damaged = lines;
    std::string& line = damaged[rng() % damaged.size()];
    if (trial % 7 == 0) {
      line.clear();
    } else {
      // Replace one number (a run of digits, '.', '-') by a wrong value.
      std::vector<std::size_t> starts;
      for (std::size_t i = 0; i < line.size(); ++i) {
        if (std::isdigit(static_cast<unsigned char>(line[i])) && (i == 0 || !std::isdigit(static_cast<unsigned char>(line[i - 1])))) {
          starts.push_back(i);
        }
      }
      if (starts.empty()) continue;
      const std::size_t a = starts[rng() % starts.size()];
      std::size_t b = a;
      while (b < line.size() && (std::isdigit(static_cast<unsigned char>(line[b])) || line[b] == '.')) ++b;
      line.replace(a, b - a, replacements[rng() % replacements.size()]);
    }
    std::string text;
    for (const std::string& l : damaged) text += l + "\n";
    try {
      LoadWorldFromString(text, "damaged.yaml");
    } catch (const InputError& e) {
      ++input_errors;
      EXPECT_EQ(e.file(), "damaged.yaml");
    } catch (const std::exception& e) {
      ADD_FAILURE() << "trial " << trial << ": " << typeid(e).name() << ": " << e.what() << "\n" << line;
    }
  }
  EXPECT_GT(input_errors, 100);
}

}  // namespace
}  // namespace simloc::sim
