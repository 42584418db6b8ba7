// Test helpers shared by the grid-map tests: an independent slab test for one axis-aligned box (the brute-force
// reference the fast traversals are checked against) and random ray directions.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <utility>

namespace simloc::map_test {

// Entry range of the ray o + t d, t in [0, max_range], into the box [lo, hi]; nullopt when it misses.
inline std::optional<double> RayBoxEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const double lo[3],
                                         const double hi[3], double max_range) {
  double t0 = 0, t1 = max_range;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return std::nullopt;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

inline Eigen::Vector3d RandomDirection(std::mt19937& rng, double max_elevation_rad) {
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI), el(-max_elevation_rad, max_elevation_rad);
  const double a = yaw(rng), e = el(rng);
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}

}  // namespace simloc::map_test
