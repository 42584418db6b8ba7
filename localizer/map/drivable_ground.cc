// Drivable ground: footprint support, slope, step, head-room and terrain extent (see drivable_ground.h).
#include "localizer/map/drivable_ground.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

// Support points as offsets from the centre: the centre, 6 at half the radius, 12 on the rim.
struct SupportPattern {
  std::array<Eigen::Vector2d, 19> offsets;
  explicit SupportPattern(double radius_m) {
    offsets[0] = Eigen::Vector2d::Zero();
    for (int k = 0; k < 6; ++k) {
      const double a = 2 * std::numbers::pi * k / 6 + std::numbers::pi / 6;
      offsets[1 + k] = 0.5 * radius_m * Eigen::Vector2d(std::cos(a), std::sin(a));
    }
    for (int k = 0; k < 12; ++k) {
      const double a = 2 * std::numbers::pi * k / 12;
      offsets[7 + k] = radius_m * Eigen::Vector2d(std::cos(a), std::sin(a));
    }
  }
};

bool Inside(const MapBounds& b, double x_m, double y_m) {
  return x_m >= b.min_x_m && x_m <= b.max_x_m && y_m >= b.min_y_m && y_m <= b.max_y_m;
}

}  // namespace

double DrivableGroundParams::SupportRadiusM() const {
  return 0.5 * std::hypot(footprint_length_m, footprint_width_m) + edge_margin_m;
}

void DrivableGroundParams::ValidateOrThrow() const {
  auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(footprint_length_m)) throw InputError("", 0, "drivable.footprint_length_m", "must be > 0");
  if (!positive(footprint_width_m)) throw InputError("", 0, "drivable.footprint_width_m", "must be > 0");
  if (!(edge_margin_m >= 0 && std::isfinite(edge_margin_m)))
    throw InputError("", 0, "drivable.edge_margin_m", "must be >= 0");
  if (!positive(height_m)) throw InputError("", 0, "drivable.height_m", "must be > 0");
  if (!(max_slope_rad > 0 && max_slope_rad < std::numbers::pi / 2))
    throw InputError("", 0, "drivable.max_slope_rad", "must be in (0, pi/2)");
  if (!positive(max_step_m)) throw InputError("", 0, "drivable.max_step_m", "must be > 0");
  if (terrain_extent && !(terrain_extent->max_x_m > terrain_extent->min_x_m &&
                          terrain_extent->max_y_m > terrain_extent->min_y_m))
    throw InputError("", 0, "drivable.terrain_extent", "must have a positive area");
}

bool IsDrivable(const Map& map, double x_m, double y_m, double z_m, const DrivableGroundParams& params) {
  const double radius = params.SupportRadiusM();
  const SupportPattern pattern(radius);
  // A support point may sit this far from the centre's height before the plane fit judges it: the rim of a
  // disc on the steepest allowed slope, plus a step.
  const double reach_m = radius * std::tan(params.max_slope_rad) + params.max_step_m;
  std::array<Eigen::Vector3d, 19> support;
  for (std::size_t k = 0; k < pattern.offsets.size(); ++k) {
    const double px = x_m + pattern.offsets[k].x(), py = y_m + pattern.offsets[k].y();
    if (params.terrain_extent && !Inside(*params.terrain_extent, px, py)) return false;
    double best = std::numeric_limits<double>::infinity();
    for (double h : map.GroundHeights(px, py))
      if (std::abs(h - z_m) < std::abs(best - z_m)) best = h;
    if (!(std::abs(best - z_m) <= reach_m)) return false;
    support[k] = Eigen::Vector3d(pattern.offsets[k].x(), pattern.offsets[k].y(), best - z_m);
  }
  // Least-squares plane dz = a + b dx + c dy through the support.
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& s : support) {
    const Eigen::Vector3d row(1.0, s.x(), s.y());
    ata += row * row.transpose();
    atb += row * s.z();
  }
  const Eigen::Vector3d plane = ata.ldlt().solve(atb);
  if (std::atan(std::hypot(plane[1], plane[2])) > params.max_slope_rad) return false;
  for (const Eigen::Vector3d& s : support)
    if (std::abs(plane[0] + plane[1] * s.x() + plane[2] * s.y() - s.z()) > params.max_step_m) return false;
  // Head-room: nothing within height_m above any support point (cast up from just above the surface).
  for (const Eigen::Vector3d& s : support) {
    const Eigen::Vector3d origin(x_m + s.x(), y_m + s.y(), z_m + s.z() + 0.02);
    if (map.Cast(origin, Eigen::Vector3d::UnitZ(), params.height_m - 0.02)) return false;
  }
  return true;
}

std::vector<double> DrivableGroundHeights(const Map& map, double x_m, double y_m, const DrivableGroundParams& params) {
  std::vector<double> out;
  for (double h : map.GroundHeights(x_m, y_m))
    if (IsDrivable(map, x_m, y_m, h, params)) out.push_back(h);
  return out;
}

}  // namespace simloc
