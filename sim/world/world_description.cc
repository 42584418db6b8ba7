#include "sim/world/world_description.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace simloc::sim {

double Heightfield::HeightAt(double x_m, double y_m) const {
  if (cols < 2 || rows < 2) return heights_m.empty() ? 0.0 : heights_m.front();
  const double u = std::clamp((x_m - origin_x_m) / cell_m, 0.0, static_cast<double>(cols - 1));
  const double v = std::clamp((y_m - origin_y_m) / cell_m, 0.0, static_cast<double>(rows - 1));
  const int i = std::min(static_cast<int>(u), cols - 2);
  const int j = std::min(static_cast<int>(v), rows - 2);
  const double fu = u - i;
  const double fv = v - j;
  const double h00 = At(i, j), h10 = At(i + 1, j), h01 = At(i, j + 1), h11 = At(i + 1, j + 1);
  // Diagonal (i, j)-(i+1, j+1): the lower-right triangle has fu >= fv.
  if (fu >= fv) return h00 + fu * (h10 - h00) + fv * (h11 - h10);
  return h00 + fv * (h01 - h00) + fu * (h11 - h01);
}

int WorldDescription::FindMaterial(const std::string& material_name) const {
  for (std::size_t i = 0; i < materials.size(); ++i) {
    if (materials[i].name == material_name) return static_cast<int>(i);
  }
  return -1;
}

const WorldPath* WorldDescription::FindPath(const std::string& path_name) const {
  for (const WorldPath& p : paths) {
    if (p.name == path_name) return &p;
  }
  return nullptr;
}

double WorldPath::LengthM() const {
  double length = 0.0;
  for (std::size_t i = 1; i < points_m.size(); ++i) length += (points_m[i] - points_m[i - 1]).norm();
  if (closed && points_m.size() > 2) length += (points_m.front() - points_m.back()).norm();
  return length;
}

double WorldPath::DistanceM(const Eigen::Vector2d& point_m, double* arclength_m) const {
  if (points_m.empty()) return std::numeric_limits<double>::infinity();
  double best = (point_m - points_m.front()).norm();
  double best_s = 0.0;
  double s = 0.0;
  const std::size_t n = points_m.size();
  const std::size_t segments = (closed && n > 2) ? n : n - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    const Eigen::Vector2d& a = points_m[k];
    const Eigen::Vector2d& b = points_m[(k + 1) % n];
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double f = len2 > 0 ? std::clamp((point_m - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (point_m - (a + f * ab)).norm();
    const double len = std::sqrt(len2);
    if (d < best) {
      best = d;
      best_s = s + f * len;
    }
    s += len;
  }
  if (arclength_m) *arclength_m = best_s;
  return best;
}

Eigen::Vector2d WorldPath::PointAt(double arclength_m) const {
  if (points_m.empty()) return Eigen::Vector2d::Zero();
  const double total = LengthM();
  if (total <= 0) return points_m.front();
  const std::size_t n = points_m.size();
  const bool loop = closed && n > 2;
  double s = loop ? std::fmod(arclength_m, total) : std::clamp(arclength_m, 0.0, total);
  if (s < 0) s += total;
  const std::size_t segments = loop ? n : n - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    const Eigen::Vector2d& a = points_m[k];
    const Eigen::Vector2d& b = points_m[(k + 1) % n];
    const double len = (b - a).norm();
    if (s <= len || k + 1 == segments) return len > 0 ? Eigen::Vector2d(a + (b - a) * std::min(1.0, s / len)) : a;
    s -= len;
  }
  return points_m.back();
}

Eigen::AlignedBox3d ShapeBounds(const Shape& s) {
  Eigen::Vector3d local_half = Eigen::Vector3d::Zero();
  switch (s.kind) {
    case ShapeKind::kBox: local_half = s.half_extents_m; break;
    case ShapeKind::kCylinder: local_half = {s.radius_m, s.radius_m, s.half_height_m}; break;
    case ShapeKind::kSphere: local_half = Eigen::Vector3d::Constant(s.radius_m); break;
    case ShapeKind::kCapsule: local_half = {s.radius_m, s.radius_m, s.half_height_m + s.radius_m}; break;
  }
  const Eigen::Matrix3d absR = s.T_world_shape.linear().cwiseAbs();
  const Eigen::Vector3d world_half = absR * local_half;
  const Eigen::Vector3d c = s.T_world_shape.translation();
  return Eigen::AlignedBox3d(c - world_half, c + world_half);
}

Eigen::AlignedBox3d WorldDescription::Bounds() const {
  Eigen::AlignedBox3d box;
  box.setEmpty();
  if (terrain.cols > 0 && !terrain.heights_m.empty()) {
    const auto [lo, hi] = std::minmax_element(terrain.heights_m.begin(), terrain.heights_m.end());
    box.extend(Eigen::Vector3d(terrain.origin_x_m, terrain.origin_y_m, *lo));
    box.extend(Eigen::Vector3d(terrain.max_x_m(), terrain.max_y_m(), *hi));
  }
  for (const Shape& s : shapes) box.extend(ShapeBounds(s));
  return box;
}

}  // namespace simloc::sim
