// Walking people: pose along the route at a time, limb swing, body parts (see walking_people.h).
#include "sim/world/walking_people.h"

#include <algorithm>
#include <cmath>

namespace simloc::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Segment k of the route: from point k to point k + 1 (the last one of a closed route back to point 0).
std::size_t SegmentCount(const WalkingPerson& p) {
  const std::size_t n = p.route_m.size();
  if (n < 2) return 0;
  return p.closed && n > 2 ? n : n - 1;
}

// The point at arclength s in [0, length] and the unit direction of its segment.
void PointOnRoute(const WalkingPerson& p, double s, Eigen::Vector2d* point, Eigen::Vector2d* direction) {
  const std::size_t n = p.route_m.size(), segments = SegmentCount(p);
  *point = p.route_m.front();
  *direction = Eigen::Vector2d::UnitX();
  for (std::size_t k = 0; k < segments; ++k) {
    const Eigen::Vector2d& a = p.route_m[k];
    const Eigen::Vector2d& b = p.route_m[(k + 1) % n];
    const double len = (b - a).norm();
    if (len <= 0) continue;
    *direction = (b - a) / len;
    if (s <= len || k + 1 == segments) {
      *point = a + (b - a) * std::clamp(s / len, 0.0, 1.0);
      return;
    }
    s -= len;
  }
}

Eigen::Isometry3d RotationAboutY(const Eigen::Vector3d& pivot, double angle_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T.translation() = pivot - T.linear() * pivot;
  return T;
}

}  // namespace

double RouteLengthM(const WalkingPerson& p) {
  const std::size_t n = p.route_m.size(), segments = SegmentCount(p);
  double length = 0.0;
  for (std::size_t k = 0; k < segments; ++k) length += (p.route_m[(k + 1) % n] - p.route_m[k]).norm();
  return length;
}

PersonState PersonStateAt(const WalkingPerson& p, const Heightfield& terrain, double t_s) {
  PersonState state;
  if (p.route_m.empty()) return state;
  const double length = RouteLengthM(p);
  const double t = std::max(0.0, t_s);
  const double walked = std::abs(p.speed_mps) * t;
  const double s = p.start_offset_m + p.speed_mps * t;  // a negative speed walks the route backwards
  double along = 0.0;
  bool backwards = p.speed_mps < 0;
  if (length > 0) {
    if (p.mode == WalkingPerson::Mode::kLoop) {
      along = std::fmod(s, length);
      if (along < 0) along += length;
    } else {
      double u = std::fmod(s, 2.0 * length);
      if (u < 0) u += 2.0 * length;
      // On the way back (u past the far end) the person faces against the route, whichever way it started.
      const bool return_leg = u > length;
      along = return_leg ? 2.0 * length - u : u;
      backwards = return_leg != (p.speed_mps < 0);
    }
  }
  Eigen::Vector2d xy, dir;
  PointOnRoute(p, along, &xy, &dir);
  if (backwards) dir = -dir;
  state.T_world_person.linear() = Eigen::AngleAxisd(std::atan2(dir.y(), dir.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  state.T_world_person.translation() = Eigen::Vector3d(xy.x(), xy.y(), terrain.HeightAt(xy.x(), xy.y()));
  state.gait_phase_rad = p.stride_m > 0 ? kPi * walked / p.stride_m : 0.0;
  return state;
}

Eigen::Isometry3d T_person_limb(const WalkingPerson& p, WalkingPerson::Limb limb, double phase) {
  using Limb = WalkingPerson::Limb;
  const double s = p.height_m / 1.75;
  const double swing = std::sin(phase);
  switch (limb) {
    case Limb::kBody: break;
    // A positive angle about +y swings the lower end backwards; the left leg goes forward as the right arm does.
    case Limb::kLeftLeg: return RotationAboutY({0.0, 0.1 * s, 0.9 * s}, -p.leg_swing_rad * swing);
    case Limb::kRightLeg: return RotationAboutY({0.0, -0.1 * s, 0.9 * s}, p.leg_swing_rad * swing);
    case Limb::kLeftArm: return RotationAboutY({0.0, 0.23 * s, 1.4 * s}, p.arm_swing_rad * swing);
    case Limb::kRightArm: return RotationAboutY({0.0, -0.23 * s, 1.4 * s}, -p.arm_swing_rad * swing);
  }
  return Eigen::Isometry3d::Identity();
}

std::vector<Shape> PeopleShapesAt(const WorldDescription& world, double t_s, std::vector<int>* person_of_shape) {
  std::vector<Shape> shapes;
  if (person_of_shape) person_of_shape->clear();
  for (std::size_t i = 0; i < world.people.size(); ++i) {
    const WalkingPerson& p = world.people[i];
    const PersonState state = PersonStateAt(p, world.terrain, t_s);
    Eigen::Isometry3d limb_pose[5];
    for (int l = 0; l < 5; ++l) {
      limb_pose[l] = state.T_world_person * T_person_limb(p, static_cast<WalkingPerson::Limb>(l), state.gait_phase_rad);
    }
    for (const WalkingPerson::Part& part : p.body) {
      Shape s = part.shape;
      s.T_world_shape = limb_pose[static_cast<int>(part.limb)] * part.shape.T_world_shape;
      s.object = -1;
      shapes.push_back(s);
      if (person_of_shape) person_of_shape->push_back(static_cast<int>(i));
    }
  }
  return shapes;
}

std::vector<WalkingPerson::Part> PersonBody(double h, int material, int legs, int skin) {
  using Limb = WalkingPerson::Limb;
  std::vector<WalkingPerson::Part> parts;
  const double s = h / 1.75;
  auto add = [&](ShapeKind kind, const Eigen::Vector3d& center, const Eigen::Matrix3d& R, int m, Limb limb) -> Shape& {
    WalkingPerson::Part part;
    part.shape.kind = kind;
    part.shape.T_world_shape = Eigen::Translation3d(center) * Eigen::Isometry3d(R);
    part.shape.material = m;
    part.limb = limb;
    parts.push_back(part);
    return parts.back().shape;
  };
  // Between two points, as the loader's Emitter::Round does.
  auto round = [&](ShapeKind kind, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int m, Limb limb) {
    const Eigen::Vector3d axis = b - a;
    const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
    Shape& shape = add(kind, 0.5 * (a + b), R, m, limb);
    shape.radius_m = radius;
    shape.half_height_m = 0.5 * axis.norm();
  };
  for (int side = -1; side <= 1; side += 2) {
    round(ShapeKind::kCapsule, {0.0, side * 0.1 * s, 0.07 * s}, {0.0, side * 0.1 * s, 0.85 * s}, 0.07 * s, legs,
          side > 0 ? Limb::kLeftLeg : Limb::kRightLeg);
    const Eigen::Vector3d shoulder(0.0, side * 0.23 * s, 1.4 * s);
    const Eigen::Vector3d hand = shoulder + Eigen::Vector3d(0.0, 0.02 * side * s, -0.6 * s);
    round(ShapeKind::kCapsule, shoulder, hand, 0.05 * s, material, side > 0 ? Limb::kLeftArm : Limb::kRightArm);
  }
  add(ShapeKind::kBox, {0, 0, 0.95 * s}, Eigen::Matrix3d::Identity(), legs, Limb::kBody).half_extents_m =
      Eigen::Vector3d(0.11 * s, 0.18 * s, 0.1 * s);
  round(ShapeKind::kCapsule, {0, 0, 1.05 * s}, {0, 0, 1.38 * s}, 0.17 * s, material, Limb::kBody);
  round(ShapeKind::kCylinder, {0, 0, 1.5 * s}, {0, 0, 1.58 * s}, 0.05 * s, skin, Limb::kBody);
  add(ShapeKind::kSphere, {0, 0, 1.65 * s}, Eigen::Matrix3d::Identity(), skin, Limb::kBody).radius_m = 0.1 * s;
  return parts;
}

std::vector<Eigen::Vector2d> OffsetRoute(const std::vector<Eigen::Vector2d>& route_m, bool closed, double offset_m) {
  std::vector<Eigen::Vector2d> pts;
  for (const Eigen::Vector2d& p : route_m) {
    if (pts.empty() || (p - pts.back()).norm() > 1e-9) pts.push_back(p);
  }
  if (closed && pts.size() > 1 && (pts.front() - pts.back()).norm() <= 1e-9) pts.pop_back();
  const std::size_t n = pts.size();
  if (offset_m == 0.0 || n < 2) return pts;
  auto left_normal = [&](std::size_t k) {  // of segment k -> k + 1
    const Eigen::Vector2d d = (pts[(k + 1) % n] - pts[k]).normalized();
    return Eigen::Vector2d(-d.y(), d.x());
  };
  std::vector<Eigen::Vector2d> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_prev = closed || i > 0, has_next = closed || i + 1 < n;
    const Eigen::Vector2d n_prev = has_prev ? left_normal((i + n - 1) % n) : left_normal(i);
    const Eigen::Vector2d n_next = has_next ? left_normal(i) : n_prev;
    Eigen::Vector2d m = n_prev + n_next;
    if (m.norm() < 1e-9) m = n_next;  // a U-turn: no mitre
    m.normalize();
    // The mitre is longer than the offset by 1 / cos(half the turn), limited at sharp corners.
    out[i] = pts[i] + m * (offset_m / std::max(0.25, m.dot(n_next)));
  }
  return out;
}

}  // namespace simloc::sim
