// PhysicsWorld: the Bullet (double precision) rigid-body simulation of one robot in one world. The terrain is a
// btHeightfieldTerrainShape with the triangulation documented in sim/world_description.h, every Shape a static
// (mass 0) body, and the robot a skid-steer chassis whose wheels are driven by motors and grip the ground only
// through friction, so it really rolls and pitches with the terrain, skids when it turns, climbs ramps and is
// stopped by obstacles. Fixed-step: each Step() advances exactly step_s(). Deterministic for identical inputs.
// Heavy object (owns the Bullet world): non-copyable. Not thread-safe; one thread drives it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "sim/robot/robot_description.h"
#include "sim/world/world_description.h"

namespace simloc::sim {

class PhysicsWorld {
 public:
  static constexpr int kNumWheels = 4;  // 0 front-left, 1 front-right, 2 rear-left, 3 rear-right

  // Builds the Bullet world and the robot. The start pose's x, y and yaw are kept; its z, roll and pitch are
  // replaced by dropping the robot onto the terrain and letting it settle (settling time is not counted in
  // time_s()). step_hz must be >= 240 (throws std::invalid_argument otherwise: a programmer error).
  PhysicsWorld(const WorldDescription& world, const RobotDescription& robot,
               const Eigen::Isometry3d& T_world_base_start, double step_hz = 240.0);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Wheel angular speed targets [rad/s] (positive drives forward), clamped to what max_speed_mps allows. The
  // motor set-points ramp towards them at max_accel_mps2 (surface speed) and the motors follow within their
  // torque limit (WheelParams::max_torque_nm); the left pair and the right pair share one command each.
  void SetWheelSpeedCommand(double left_rps, double right_rps);
  // Body velocity [m/s, rad/s] converted to wheel speeds with the nominal track and wheel radius, clamped by
  // DriveLimits (speed, yaw rate and acceleration).
  void SetVelocityCommand(double v_mps, double omega_rps);

  // One fixed physics step of step_s().
  void Step();

  // Kidnaps the robot: puts it down at the target's x, y and yaw as the constructor does (z from what lies
  // below, a z below the terrain meaning the ground; roll and pitch from the wheel contacts), at rest (chassis
  // and wheel speeds zeroed, motor set-points too, so it starts again from a stand). Time and the wheel angles
  // go on unchanged, so wheel odometry never sees the jump. No settling: the robot drops the last centimetre in
  // the following steps. Throws std::invalid_argument for a non-finite pose (a programmer error; scenario
  // events are checked when they are parsed).
  void Teleport(const Eigen::Isometry3d& T_world_base_target);

  double time_s() const;  // simulated time since construction (after settling)
  double step_s() const;  // 1 / step_hz

  // Base frame: centre of the chassis footprint on the wheel-contact plane, rolling and pitching with the chassis.
  Eigen::Isometry3d T_world_base() const;
  Eigen::Vector3d linear_velocity_world_mps() const;  // of the base origin
  Eigen::Vector3d angular_velocity_world_rps() const;
  Eigen::Vector3d linear_acceleration_world_mps2() const;  // of the base origin, finite difference over the last step
  // Cumulative wheel rotation [rad] about the wheel axle, positive when the wheel drives forward; for encoders.
  double wheel_angle_rad(int wheel) const;
  // True when the chassis touched a non-terrain shape in the last step (wheels standing on a shape, e.g. a ramp,
  // do not count; the chassis box covers the wheels in plan view, so running into something is a chassis contact).
  bool in_contact_with_obstacle() const;
  // True when the chassis touched a walking person (WorldDescription::people) in the last step. People are
  // kinematic capsules that follow their routes whatever is in the way: they push the robot aside.
  bool in_contact_with_person() const;

  const RobotDescription& robot() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The Bullet build the physics links: its version number (e.g. 305) and whether it is double precision, for
// run.json, so that code outside sim/physics/ needs no Bullet header.
struct BulletBuildInfo {
  int version = 0;
  bool double_precision = false;
};
BulletBuildInfo BulletBuild();

}  // namespace simloc::sim
