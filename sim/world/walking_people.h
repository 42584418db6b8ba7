// Walking people: where each WalkingPerson of a world (world_description.h, `people:` in docs/formats.md) is at
// a sim time, and its body's primitives there. A pure function of the time and the description (no state, no
// random numbers), so the laser, the camera and Bullet, which each ask at their own ticks, agree, and the same
// scenario and seed give the same run. The person walks at speed_mps along its route from start_offset_m,
// round and round (loop) or there and back (ping_pong), facing the way it walks, its feet on the terrain; its
// legs and arms swing about the hips and shoulders with the distance walked (one leg cycle per two strides).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "sim/world/world_description.h"

namespace simloc::sim {

// Length of the route [m], the closing segment included when it is closed.
double RouteLengthM(const WalkingPerson& person);

struct PersonState {
  Eigen::Isometry3d T_world_person = Eigen::Isometry3d::Identity();  // feet centre on the ground, x forward
  double gait_phase_rad = 0.0;  // pi * distance walked / stride_m; 0 for a person standing still
};

PersonState PersonStateAt(const WalkingPerson& person, const Heightfield& terrain, double t_s);

// The limb's frame in the person frame at a gait phase: a rotation about the hip (legs) or the shoulder (arms)
// about the person's y axis; identity for the body. Parts of that limb are placed by T_person_limb * part.
Eigen::Isometry3d T_person_limb(const WalkingPerson& person, WalkingPerson::Limb limb, double gait_phase_rad);

// Every part of every person of the world at t_s, in the world frame (Shape::object = -1). person_of_shape,
// when given, receives the index into world.people of each returned shape.
std::vector<Shape> PeopleShapesAt(const WorldDescription& world, double t_s, std::vector<int>* person_of_shape = nullptr);

// A person's primitives standing still (arms hanging, facing local +x, feet at z = 0) in the person frame,
// scaled to height_m: the same body as the static `person` object kind with arm_swing_deg 0.
std::vector<WalkingPerson::Part> PersonBody(double height_m, int material, int legs_material, int skin_material);

// The route moved sideways by offset_m (> 0: to the left of the direction of travel), corners mitred; closed
// routes stay closed. Consecutive duplicate points are dropped first.
std::vector<Eigen::Vector2d> OffsetRoute(const std::vector<Eigen::Vector2d>& route_m, bool closed, double offset_m);

}  // namespace simloc::sim
