// Tests for the shipped image-database scenarios (scenarios/office_image_db.yaml, office_image_query.yaml):
// both load, the database lap is long and dense enough for >= 120 images, the query run takes a different
// route through a world with occluders and worse light, and the query route is drivable in both offices.
// Cheap: nothing is simulated or rendered.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/world/world_description.h"
#include "sim/world/world_loader.h"

namespace simloc::sim {
namespace {

const std::filesystem::path kData = std::filesystem::path(SIMLOC_DATA_DIR);
constexpr double kRobotHalfWidthM = 0.25;
constexpr double kRobotHeightM = 1.5;

double RouteLengthM(const RouteSpec& r) {
  double length = 0.0;
  for (std::size_t i = 1; i < r.points_m.size(); ++i) length += (r.points_m[i] - r.points_m[i - 1]).norm();
  if (r.loop) length += (r.points_m.front() - r.points_m.back()).norm();
  return length;
}

// Smallest 2-D distance from the path centre line to the bounding box of any shape the robot could hit.
double BoundsClearanceM(const WorldDescription& w, const WorldPath& path) {
  double min_m = 1e9;
  for (double s = 0; s < path.LengthM(); s += 0.1) {
    const Eigen::Vector2d p = path.PointAt(s);
    for (const Shape& shape : w.shapes) {
      const Eigen::AlignedBox3d b = ShapeBounds(shape);
      if (b.min().z() > kRobotHeightM || b.max().z() < 0.0) continue;
      min_m = std::min(min_m, Eigen::AlignedBox2d(b.min().head<2>(), b.max().head<2>()).exteriorDistance(p));
    }
  }
  return min_m;
}

// The same for a polyline of waypoints, sampled every 0.05 m.
double PointsClearanceM(const WorldDescription& w, const std::vector<Eigen::Vector2d>& points) {
  double min_m = 1e9;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double len = (points[i] - points[i - 1]).norm();
    for (double s = 0; s <= len; s += 0.05) {
      const Eigen::Vector2d p = points[i - 1] + (len > 0 ? s / len : 0.0) * (points[i] - points[i - 1]);
      for (const Shape& shape : w.shapes) {
        const Eigen::AlignedBox3d b = ShapeBounds(shape);
        if (b.min().z() > kRobotHeightM || b.max().z() < 0.0) continue;
        min_m = std::min(min_m, Eigen::AlignedBox2d(b.min().head<2>(), b.max().head<2>()).exteriorDistance(p));
      }
    }
  }
  return min_m;
}

TEST(ImageDbTest, DatabaseScenarioGivesAtLeast120Images) {
  const Scenario s = LoadScenario(kData / "scenarios" / "office_image_db.yaml");
  EXPECT_EQ(s.world.name, "office");
  ASSERT_TRUE(s.robot.camera.enabled);
  ASSERT_GT(s.robot.camera.rate_hz, 0.0);
  ASSERT_EQ(s.controller.kind, ControllerSpec::Kind::kWaypoints);
  const RouteSpec& r = s.controller.route;
  // Its own waypoints (scripts/experiments/place_db_route.py): the tour with circles at stations, so every
  // place is seen in every heading; the robot stays clear of everything.
  EXPECT_TRUE(r.path_name.empty());
  const WorldDescription w = LoadWorld(kData / "worlds" / "office.yaml");
  EXPECT_GE(PointsClearanceM(w, r.points_m), 0.3 + kRobotHalfWidthM);
  // The robot never drives faster than speed_mps, so the lap takes at least length / speed; the duration must
  // not cut it short.
  const double drive_s = RouteLengthM(r) / r.speed_mps * std::max(1, r.laps);
  EXPECT_GE(drive_s * s.robot.camera.rate_hz, 120.0);
  EXPECT_GE(s.duration_s * s.robot.camera.rate_hz, 120.0);
  EXPECT_GE(s.duration_s, 1.5 * drive_s);
  // Spread through both rooms (the partition is at x = 10).
  const auto [xmin, xmax] = std::minmax_element(r.points_m.begin(), r.points_m.end(),
                                                [](const auto& a, const auto& b) { return a.x() < b.x(); });
  EXPECT_LT(xmin->x(), 5.0);
  EXPECT_GT(xmax->x(), 11.0);
}

TEST(ImageDbTest, QueryScenarioDiffersFromTheDatabase) {
  const Scenario db = LoadScenario(kData / "scenarios" / "office_image_db.yaml");
  const Scenario q = LoadScenario(kData / "scenarios" / "office_image_query.yaml");
  ASSERT_TRUE(q.robot.camera.enabled);
  EXPECT_GT(q.robot.camera.rate_hz, 0.0);
  EXPECT_NE(q.controller.route.path_name, db.controller.route.path_name);
  EXPECT_NE(q.controller.route.points_m, db.controller.route.points_m);
  // Occluders: more objects than the database's office; bad light: much less ambient.
  EXPECT_GT(q.world.objects.size(), db.world.objects.size());
  EXPECT_LT(q.world.lighting.ambient.maxCoeff(), 0.6 * db.world.lighting.ambient.maxCoeff());
  // Another viewpoint: the camera is mounted differently.
  EXPECT_FALSE(q.robot.camera.T_base_camera.isApprox(db.robot.camera.T_base_camera, 1e-6));
  const double drive_s = RouteLengthM(q.controller.route) / q.controller.route.speed_mps;
  EXPECT_GE(q.duration_s, 1.5 * drive_s);
}

TEST(ImageDbTest, QueryRouteIsClearInBothOffices) {
  for (const char* name : {"office", "office_cluttered"}) {
    SCOPED_TRACE(name);
    const WorldDescription w = LoadWorld(kData / "worlds" / (std::string(name) + ".yaml"));
    const WorldPath* route = w.FindPath("office_query");
    ASSERT_NE(route, nullptr);
    EXPECT_GE(BoundsClearanceM(w, *route), 0.8 + kRobotHalfWidthM);
    const WorldPath* tour = w.FindPath("office_tour");
    ASSERT_NE(tour, nullptr);
    EXPECT_GE(BoundsClearanceM(w, *tour), 0.8 + kRobotHalfWidthM);
  }
}

}  // namespace
}  // namespace simloc::sim
