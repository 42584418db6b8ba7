// Map: the localizer's view of the world as something to ray-cast into and to stand on.
// Implementations (MLS, elevation) answer exactly under their own model. Maps are immutable after loading,
// so every const method is safe to call from several threads.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace simloc {

struct Ray {
  Eigen::Vector3f origin_m;   // world frame
  Eigen::Vector3f direction;  // world frame, unit length
  // This ray's own range limit [m]; CastBatch uses the smaller of it and the batch's max_range_m. A caller that
  // only needs to know "nothing before r" (a beam model far beyond its measurement) stops the walk there.
  float max_range_m = std::numeric_limits<float>::infinity();
};

struct MapBounds {
  double min_x_m = 0, min_y_m = 0, max_x_m = 0, max_y_m = 0;
};

class Map {
 public:
  virtual ~Map() = default;

  // Range [m] along the unit direction to the first surface, or nullopt when none within max_range_m.
  virtual std::optional<double> Cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                                     double max_range_m) const = 0;

  // Casts every ray; ranges_m_out[i] = range or a negative value for "no hit" within
  // min(max_range_m, rays[i].max_range_m). Results equal Cast() with that range exactly, whatever the thread
  // count (threads <= 0: all cores).
  virtual void CastBatch(std::span<const Ray> rays, double max_range_m, std::span<float> ranges_m_out,
                         int threads) const = 0;

  // Heights [m] of the drivable surfaces under (x, y), ascending; empty when unknown or not drivable.
  virtual std::vector<double> GroundHeights(double x_m, double y_m) const = 0;

  virtual MapBounds Bounds() const = 0;
  virtual std::string Kind() const = 0;
  // True when the map holds only the highest surface of each cell (a 2.5-D elevation map seen from the air):
  // what lies under a canopy, an eave or a bridge is unknown to it, not absent.
  virtual bool TopSurfaceOnly() const { return false; }
};

}  // namespace simloc
