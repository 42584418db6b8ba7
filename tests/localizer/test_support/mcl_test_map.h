// A tiny exact Map for the MCL tests, and the scans the tests cast in it: a flat floor at z = 0 inside the bounds, solid axis-aligned boxes
// (walls, blocks, an elevated deck), and optional drivable deck tops, so the localizer tests do not depend
// on the map implementations.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "localizer/map/map.h"
#include "localizer/common/messages.h"

namespace simloc::testing {

class BoxWorldMap final : public Map {
 public:
  struct Box {
    Eigen::AlignedBox3d box;
    bool drivable_top = false;  // its top counts as ground (a bridge deck)
  };

  // A solid block from the floor (z = -1) up to z1 over [x0, x1] x [y0, y1].
  static Box Solid(double x0, double y0, double x1, double y1, double z1) {
    return {Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, -1), Eigen::Vector3d(x1, y1, z1)), false};
  }

  BoxWorldMap(MapBounds bounds, std::vector<Box> boxes, double floor_slope_x = 0.0)
      : bounds_(bounds), boxes_(std::move(boxes)), slope_x_(floor_slope_x) {}

  // A 20 x 14 m room with an asymmetric set of blocks (so the pose is observable).
  static BoxWorldMap Room() {
    MapBounds b{0, 0, 20, 14};
    std::vector<Box> boxes;
    auto add = [&](double x0, double y0, double x1, double y1, double z1) { boxes.push_back(Solid(x0, y0, x1, y1, z1)); };
    add(-0.5, -0.5, 20.5, 0, 3);  // walls
    add(-0.5, 14, 20.5, 14.5, 3);
    add(-0.5, 0, 0, 14, 3);
    add(20, 0, 20.5, 14, 3);
    add(4, 3, 5, 6, 2);  // blocks
    add(12, 9, 15, 10, 1.5);
    add(15, 2, 16, 3, 2.5);
    add(7, 10, 8.5, 11.5, 2);
    return BoxWorldMap(b, boxes);
  }

  // Not Room(): the same floor, but walls at 12 x 9 m and a grid of pillars, so no pose in Room() explains its
  // scans (the wrong-map tests).
  static BoxWorldMap PillarHall() {
    MapBounds b{0, 0, 20, 14};
    std::vector<Box> boxes;
    auto add = [&](double x0, double y0, double x1, double y1, double z1) { boxes.push_back(Solid(x0, y0, x1, y1, z1)); };
    add(-0.5, -0.5, 12.5, 0, 3);
    add(-0.5, 9, 12.5, 9.5, 3);
    add(-0.5, 0, 0, 9, 3);
    add(12, 0, 12.5, 9, 3);
    for (double x : {1.5, 4.5, 7.5, 10.5})
      for (double y : {1.0, 3.5, 6.5}) add(x - 0.2, y - 0.2, x + 0.2, y + 0.2, 3);
    return BoxWorldMap(b, boxes);
  }

  // A 20 x 10 m room whose walls and blocks are symmetric under a half turn about its centre (10, 5): the pose
  // (x, y, yaw) and (20 - x, 10 - y, yaw + pi) see the same scans.
  static BoxWorldMap SymmetricRoom() {
    MapBounds b{0, 0, 20, 10};
    std::vector<Box> boxes;
    auto add = [&](double x0, double y0, double x1, double y1, double z1) {
      boxes.push_back(Solid(x0, y0, x1, y1, z1));
      boxes.push_back(Solid(20 - x1, 10 - y1, 20 - x0, 10 - y0, z1));
    };
    add(-0.5, -0.5, 20.5, 0, 3);  // walls (each with its twin)
    add(-0.5, 0, 0, 10, 3);
    add(4, 1, 5, 3, 2);  // blocks
    add(8, 7, 9, 8.5, 2);
    return BoxWorldMap(b, boxes);
  }

  std::optional<double> Cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                             double max_range_m) const override {
    double best = std::numeric_limits<double>::infinity();
    // Floor z = slope * x.
    const double dz = direction.z() - slope_x_ * direction.x();
    const double h0 = origin_m.z() - slope_x_ * origin_m.x();
    if (dz < -1e-12 && h0 >= 0) {
      const double t = -h0 / dz;
      const Eigen::Vector3d p = origin_m + t * direction;
      if (p.x() >= bounds_.min_x_m && p.x() <= bounds_.max_x_m && p.y() >= bounds_.min_y_m && p.y() <= bounds_.max_y_m)
        best = t;
    }
    for (const Box& b : boxes_) {
      double t0 = 0.0, t1 = best;
      bool hit = true;
      for (int a = 0; a < 3 && hit; ++a) {
        if (std::abs(direction[a]) < 1e-12) {
          if (origin_m[a] < b.box.min()[a] || origin_m[a] > b.box.max()[a]) hit = false;
          continue;
        }
        double ta = (b.box.min()[a] - origin_m[a]) / direction[a];
        double tb = (b.box.max()[a] - origin_m[a]) / direction[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) hit = false;
      }
      if (hit && t0 < best) best = t0;
    }
    if (best <= max_range_m) return best;
    return std::nullopt;
  }

  void CastBatch(std::span<const Ray> rays, double max_range_m, std::span<float> ranges_m_out,
                 int threads) const override {
    const int n = static_cast<int>(rays.size());
#pragma omp parallel for num_threads(threads > 0 ? threads : 2)
    for (int i = 0; i < n; ++i) {
      const auto r = Cast(rays[i].origin_m.cast<double>(), rays[i].direction.cast<double>(),
                          std::min(max_range_m, static_cast<double>(rays[i].max_range_m)));
      ranges_m_out[i] = r ? static_cast<float>(*r) : -1.0f;
    }
  }

  std::vector<double> GroundHeights(double x_m, double y_m) const override {
    if (x_m < bounds_.min_x_m || x_m > bounds_.max_x_m || y_m < bounds_.min_y_m || y_m > bounds_.max_y_m) return {};
    std::vector<double> heights;
    bool floor_blocked = false;
    for (const Box& b : boxes_) {
      if (x_m < b.box.min().x() || x_m > b.box.max().x() || y_m < b.box.min().y() || y_m > b.box.max().y()) continue;
      if (b.drivable_top) {
        heights.push_back(b.box.max().z());
      } else {
        floor_blocked = true;
      }
    }
    if (!floor_blocked) heights.push_back(slope_x_ * x_m);
    std::sort(heights.begin(), heights.end());
    return heights;
  }

  MapBounds Bounds() const override { return bounds_; }
  std::string Kind() const override { return "test-boxes"; }

 private:
  MapBounds bounds_;
  std::vector<Box> boxes_;
  double slope_x_;
};

// A 181-beam, 180-deg scan (80 m max range) cast in `map` from T_world_base * T_base_laser, stamped stamp_s.
// With rng, every hit gets N(0, 1 cm) range noise, drawn in beam order.
inline LaserScan SimulateScan(const Map& map, const Eigen::Isometry3d& T_world_base, const Eigen::Isometry3d& T_base_laser,
                              std::mt19937_64* rng = nullptr, double stamp_s = 0.0) {
  LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.max_range_m = 80.0;
  scan.T_base_laser = T_base_laser;
  std::normal_distribution<double> noise(0.0, 0.01);
  const Eigen::Isometry3d T_world_laser = T_world_base * T_base_laser;
  for (int i = 0; i < 181; ++i) {
    const double a = -std::numbers::pi / 2 + i * std::numbers::pi / 180;
    scan.angles_rad.push_back(static_cast<float>(a));
    const Eigen::Vector3d dir = T_world_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    const auto r = map.Cast(T_world_laser.translation(), dir, scan.max_range_m);
    const double range = r ? *r + (rng ? noise(*rng) : 0.0) : scan.max_range_m;
    scan.ranges_m.push_back(static_cast<float>(range));
    scan.max_range.push_back(r ? 0 : 1);
  }
  return scan;
}

}  // namespace simloc::testing
