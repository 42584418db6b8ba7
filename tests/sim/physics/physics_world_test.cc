// Tests for PhysicsWorld: the Bullet terrain matches Heightfield::HeightAt, and the skid-steer robot drives,
// climbs, is stopped by walls, turns in place, follows the terrain and is deterministic. Worlds are built in code.
#include "sim/physics/physics_world.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "localizer/common/pose.h"
#include "sim/physics/internal/physics_terrain.h"
#include "sim/world/walking_people.h"

namespace simloc::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

WorldDescription FlatWorld(double size_m = 40.0, double cell_m = 0.5) {
  WorldDescription w;
  w.name = "flat";
  w.materials.push_back(Material{});
  Heightfield& hf = w.terrain;
  hf.cols = static_cast<int>(size_m / cell_m) + 1;
  hf.rows = hf.cols;
  hf.cell_m = cell_m;
  hf.origin_x_m = -size_m / 2;
  hf.origin_y_m = -size_m / 2;
  hf.heights_m.assign(static_cast<std::size_t>(hf.cols) * hf.rows, 0.0f);
  return w;
}

Shape Box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double pitch_rad = 0.0) {
  Shape s;
  s.kind = ShapeKind::kBox;
  s.T_world_shape = MakePose(centre.x(), centre.y(), centre.z(), 0.0, pitch_rad, 0.0);
  s.half_extents_m = half;
  return s;
}

// Drives with a constant velocity command for `seconds`.
void Drive(PhysicsWorld& physics, double v_mps, double omega_rps, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / physics.step_s()));
  for (int i = 0; i < steps; ++i) {
    physics.SetVelocityCommand(v_mps, omega_rps);
    physics.Step();
  }
}

// The Pioneer as robots/pioneer2at.yaml describes it: its gear motors stall at about 3 Nm per wheel, below the
// tyres' grip, so it stalls against a wall instead of climbing it.
RobotDescription Pioneer() {
  RobotDescription r;
  r.wheels.max_torque_nm = 3.0;
  return r;
}

double Yaw(const Eigen::Isometry3d& T) { return RpyFromRotation(T.linear()).yaw_rad; }

TEST(PhysicsWorldTest, BulletHeightfieldMatchesDocumentedTriangulation) {
  // Irregular heights so that either diagonal choice gives visibly different surfaces.
  WorldDescription w = FlatWorld(10.0, 0.5);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> h(-0.5f, 0.8f);
  for (float& v : w.terrain.heights_m) v = h(rng);
  w.terrain.origin_x_m = 3.0;
  w.terrain.origin_y_m = -7.0;

  const Heightfield& hf = w.terrain;
  const std::unique_ptr<internal::TerrainShape> terrain = internal::MakeTerrainShape(hf);
  btCollisionObject object;
  object.setCollisionShape(terrain->shape.get());
  object.setWorldTransform(terrain->T_world_shape);

  constexpr double kToleranceM = 1e-5;  // heights are floats
  std::uniform_real_distribution<double> ux(hf.origin_x_m + 0.01, hf.max_x_m() - 0.01);
  std::uniform_real_distribution<double> uy(hf.origin_y_m + 0.01, hf.max_y_m() - 0.01);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const double x = ux(rng), y = uy(rng);
    btTransform from, to;
    from.setIdentity();
    to.setIdentity();
    from.setOrigin(btVector3(x, y, 10.0));
    to.setOrigin(btVector3(x, y, -10.0));
    btCollisionWorld::ClosestRayResultCallback cb(from.getOrigin(), to.getOrigin());
    btCollisionWorld::rayTestSingle(from, to, &object, terrain->shape.get(), terrain->T_world_shape, cb);
    ASSERT_TRUE(cb.hasHit()) << x << " " << y;
    EXPECT_NEAR(cb.m_hitPointWorld.z(), hf.HeightAt(x, y), kToleranceM) << "at " << x << ", " << y;
    ++checked;
  }
  EXPECT_EQ(checked, 2000);
}

TEST(PhysicsWorldTest, RestsOnFlatGroundWithBaseOnContactPlane) {
  const WorldDescription w = FlatWorld();
  PhysicsWorld physics(w, Pioneer(), MakePose(1.0, 2.0, 5.0, 0.3, -0.2, 0.7));
  const Eigen::Isometry3d T = physics.T_world_base();
  const Rpy rpy = RpyFromRotation(T.linear());
  EXPECT_NEAR(T.translation().z(), 0.0, 0.003);  // start z, roll and pitch were replaced
  EXPECT_NEAR(rpy.roll_rad, 0.0, 1e-3);
  EXPECT_NEAR(rpy.pitch_rad, 0.0, 1e-3);
  EXPECT_NEAR(rpy.yaw_rad, 0.7, 1e-3);
  EXPECT_NEAR(T.translation().x(), 1.0, 0.005);
  EXPECT_NEAR(T.translation().y(), 2.0, 0.005);
  EXPECT_DOUBLE_EQ(physics.time_s(), 0.0);
  EXPECT_LT(physics.linear_velocity_world_mps().norm(), 0.01);
  // At rest the accelerometer-to-be sees no motion.
  physics.Step();
  EXPECT_LT(physics.linear_acceleration_world_mps2().norm(), 0.2);
  EXPECT_NEAR(physics.time_s(), 1.0 / 240.0, 1e-12);
}

TEST(PhysicsWorldTest, StartHeightPicksTheSurfaceBelowIt) {
  WorldDescription w = FlatWorld();
  const double deck_top_m = 2.0;
  w.shapes.push_back(Box(Eigen::Vector3d(0.0, 0.0, deck_top_m - 0.1), Eigen::Vector3d(3.0, 2.0, 0.1)));
  PhysicsWorld on_deck(w, Pioneer(), MakePose(0.0, 0.0, deck_top_m, 0, 0, 0));
  EXPECT_NEAR(on_deck.T_world_base().translation().z(), deck_top_m, 0.003);
  PhysicsWorld under_deck(w, Pioneer(), MakePose(0.0, 0.0, 0.0, 0, 0, 0));
  EXPECT_NEAR(under_deck.T_world_base().translation().z(), 0.0, 0.003);
}

TEST(PhysicsWorldTest, StraightDriveOfTenMetresIsWithinTwoPercent) {
  const WorldDescription w = FlatWorld();
  PhysicsWorld physics(w, Pioneer(), MakePose(-8.0, 0.0, 0.0, 0, 0, 0));
  const Eigen::Vector3d start = physics.T_world_base().translation();
  const double v = 0.5;
  // Drive until the wheel odometry says 10 m, then stop and measure the ground truth.
  const double radius = physics.robot().wheels.radius_m;
  while (0.25 * (physics.wheel_angle_rad(0) + physics.wheel_angle_rad(1) + physics.wheel_angle_rad(2) +
                 physics.wheel_angle_rad(3)) * radius < 10.0) {
    physics.SetVelocityCommand(v, 0.0);
    physics.Step();
    ASSERT_LT(physics.time_s(), 40.0);
  }
  Drive(physics, 0.0, 0.0, 1.5);
  const Eigen::Vector3d end = physics.T_world_base().translation();
  const double distance = (end - start).head<2>().norm();
  EXPECT_NEAR(distance, 10.0, 0.2);
  EXPECT_NEAR(end.y(), start.y(), 0.1);  // straight
  EXPECT_NEAR(Yaw(physics.T_world_base()), 0.0, 0.01);
  EXPECT_LT(physics.linear_velocity_world_mps().norm(), 0.01);  // stopped
  EXPECT_FALSE(physics.in_contact_with_obstacle());
  // Time check: 10 m at 0.5 m/s with a 1 m/s^2 ramp.
  EXPECT_NEAR(physics.time_s(), 20.0 + 0.25 + 1.5, 0.5);
}

TEST(PhysicsWorldTest, ClimbsATenDegreeRampOntoAPlatform) {
  WorldDescription w = FlatWorld();
  const double slope = 10.0 * kPi / 180.0;
  const double ramp_length = 4.0, thickness = 0.2;
  const double rise = ramp_length * std::sin(slope);
  const double run = ramp_length * std::cos(slope);
  // The top face starts at ground level at x = 0 and rises towards +x (negative pitch lifts the +x end).
  const Eigen::Vector3d top_mid(0.5 * run, 0.0, 0.5 * rise);
  const Eigen::Vector3d top_normal = RotationFromRpy({0.0, -slope, 0.0}) * Eigen::Vector3d::UnitZ();
  w.shapes.push_back(Box(top_mid - 0.5 * thickness * top_normal,
                         Eigen::Vector3d(0.5 * ramp_length, 1.5, 0.5 * thickness), -slope));
  // Platform at the top, flush with the ramp's upper edge.
  w.shapes.push_back(Box(Eigen::Vector3d(run + 2.0, 0.0, rise - 0.5 * thickness),
                         Eigen::Vector3d(2.0, 1.5, 0.5 * thickness)));
  PhysicsWorld physics(w, Pioneer(), MakePose(-1.5, 0.0, 0.0, 0, 0, 0));
  double max_pitch = 0.0;
  for (int i = 0; i < static_cast<int>(14.0 / physics.step_s()); ++i) {
    physics.SetVelocityCommand(0.5, 0.0);
    physics.Step();
    const Eigen::Isometry3d T = physics.T_world_base();
    const double pitch = RpyFromRotation(T.linear()).pitch_rad;
    max_pitch = std::min(max_pitch, pitch);
    // Mid-ramp: nose up (negative pitch about y, REP-103) by the ramp angle; the tyres add a little.
    if (std::abs(T.translation().x() - 0.5 * run) < 0.5) {
      EXPECT_FALSE(physics.in_contact_with_obstacle());  // standing on a shape is not running into it
      EXPECT_NEAR(pitch, -slope, 0.015);
      EXPECT_NEAR(T.translation().z(), T.translation().x() * std::tan(slope), 0.02);
    }
    if (T.translation().x() > run + 1.5) break;
  }
  const Eigen::Isometry3d T = physics.T_world_base();
  EXPECT_GT(T.translation().x(), run + 1.0) << "did not get up the ramp";
  EXPECT_NEAR(T.translation().z(), rise, 0.02);
  EXPECT_NEAR(RpyFromRotation(T.linear()).pitch_rad, 0.0, 0.01);  // level again on the platform
  EXPECT_GT(max_pitch, -slope - 0.05);                               // no bouncing at the transitions
}

TEST(PhysicsWorldTest, IsStoppedByAWall) {
  WorldDescription w = FlatWorld();
  const double wall_x = 3.0;
  w.shapes.push_back(Box(Eigen::Vector3d(wall_x + 0.1, 0.0, 1.0), Eigen::Vector3d(0.1, 3.0, 1.0)));
  PhysicsWorld physics(w, Pioneer(), MakePose(0.0, 0.0, 0.0, 0, 0, 0));
  bool touched = false;
  for (int i = 0; i < static_cast<int>(10.0 / physics.step_s()); ++i) {
    physics.SetVelocityCommand(0.7, 0.0);
    physics.Step();
    touched = touched || physics.in_contact_with_obstacle();
  }
  const Eigen::Isometry3d T = physics.T_world_base();
  const double front_x = T.translation().x() + 0.5 * physics.robot().body.size_m.x();
  EXPECT_TRUE(touched);
  EXPECT_TRUE(physics.in_contact_with_obstacle());  // still pushing against it
  EXPECT_LT(front_x, wall_x + 0.02);                // did not pass through
  EXPECT_GT(front_x, wall_x - 0.05);                // and is right in front of it
  EXPECT_LT(std::abs(physics.linear_velocity_world_mps().x()), 0.05);
  const Rpy rpy = RpyFromRotation(T.linear());
  EXPECT_NEAR(rpy.pitch_rad, 0.0, 0.03);  // it stalls: no wheelie up the wall
  EXPECT_NEAR(rpy.yaw_rad, 0.0, 0.02);
}

TEST(PhysicsWorldTest, RollsUpAFiveCentimetreKerb) {
  WorldDescription w = FlatWorld();
  const double kerb_m = 0.05;
  w.shapes.push_back(Box(Eigen::Vector3d(4.0, 0.0, 0.5 * kerb_m), Eigen::Vector3d(2.0, 3.0, 0.5 * kerb_m)));
  PhysicsWorld physics(w, Pioneer(), MakePose(0.0, 0.0, 0.0, 0, 0, 0));
  Drive(physics, 0.4, 0.0, 10.0);
  const Eigen::Isometry3d T = physics.T_world_base();
  EXPECT_GT(T.translation().x(), 3.0);
  EXPECT_NEAR(T.translation().z(), kerb_m, 0.005);
  EXPECT_NEAR(RpyFromRotation(T.linear()).pitch_rad, 0.0, 0.01);
}

TEST(PhysicsWorldTest, WheelSpeedCommandsDriveEachSide) {
  const WorldDescription w = FlatWorld();
  PhysicsWorld physics(w, Pioneer(), MakePose(0.0, 0.0, 0.0, 0, 0, 0));
  // Right side faster: a left (counter-clockwise) arc.
  for (int i = 0; i < 4 * 240; ++i) {
    physics.SetWheelSpeedCommand(2.0, 4.0);
    physics.Step();
  }
  const Eigen::Isometry3d T = physics.T_world_base();
  EXPECT_GT(T.translation().x(), 0.5);
  EXPECT_GT(T.translation().y(), 0.05);
  EXPECT_GT(Yaw(T), 0.1);
  EXPECT_GT(physics.angular_velocity_world_rps().z(), 0.0);
  // Encoders follow the commands (held motors, set-points ramped at max_accel_mps2) and are cumulative.
  const double duration_s = 4.0;
  const double accel_rps2 = physics.robot().limits.max_accel_mps2 / physics.robot().wheels.radius_m;
  auto expected_angle = [&](double rps) { return rps * duration_s - 0.5 * rps * rps / accel_rps2; };
  EXPECT_NEAR(physics.wheel_angle_rad(0), expected_angle(2.0), 0.02);
  EXPECT_NEAR(physics.wheel_angle_rad(1), expected_angle(4.0), 0.02);
  // Each side shares one command; a motor may briefly hit its torque limit, so the pairs agree only closely.
  EXPECT_NEAR(physics.wheel_angle_rad(2), physics.wheel_angle_rad(0), 0.01);
  EXPECT_NEAR(physics.wheel_angle_rad(3), physics.wheel_angle_rad(1), 0.01);
  // Commands beyond max_speed_mps are clamped.
  for (int i = 0; i < 3 * 240; ++i) {
    physics.SetWheelSpeedCommand(100.0, 100.0);
    physics.Step();
  }
  EXPECT_NEAR(physics.linear_velocity_world_mps().norm(), physics.robot().limits.max_speed_mps, 0.02);
  EXPECT_THROW(physics.wheel_angle_rad(4), std::out_of_range);
}

TEST(PhysicsWorldTest, TurnsInPlaceWithSkidAndStaysPut) {
  const WorldDescription w = FlatWorld();
  PhysicsWorld physics(w, Pioneer(), MakePose(0.0, 0.0, 0.0, 0, 0, 0));
  const Eigen::Vector3d start = physics.T_world_base().translation();
  const double omega = 0.8;
  double yaw_total = 0.0, last = Yaw(physics.T_world_base());
  for (int i = 0; i < static_cast<int>(3.0 / physics.step_s()); ++i) {
    physics.SetVelocityCommand(0.0, omega);
    physics.Step();
    const double y = Yaw(physics.T_world_base());
    yaw_total += WrapAngle(y - last);
    last = y;
  }
  Drive(physics, 0.0, 0.0, 0.5);
  yaw_total += WrapAngle(Yaw(physics.T_world_base()) - last);
  const double nominal = omega * 3.0;
  // Positive omega turns left (counter-clockwise seen from above); skid makes it turn less than nominal.
  EXPECT_GT(yaw_total, 0.4 * nominal);
  EXPECT_LT(yaw_total, 1.0 * nominal);
  EXPECT_LT((physics.T_world_base().translation() - start).head<2>().norm(), 0.03);
  // Lateral scrub: the wheels rolled further than the chassis turned them (effective track > nominal track).
  const double left_m = physics.wheel_angle_rad(0) * physics.robot().wheels.radius_m;
  const double right_m = physics.wheel_angle_rad(1) * physics.robot().wheels.radius_m;
  EXPECT_LT(left_m, 0.0);
  EXPECT_GT(right_m, 0.0);
  const double odometry_yaw = (right_m - left_m) / physics.robot().wheels.track_m;
  EXPECT_GT(odometry_yaw, yaw_total * 1.1);
}

TEST(PhysicsWorldTest, RollAndPitchFollowARollingHeightfield) {
  WorldDescription w = FlatWorld(30.0, 0.25);
  Heightfield& hf = w.terrain;
  const double k = 2.0 * kPi / 12.0, amp = 0.5;  // peak slope amp * k ~ 15 deg
  for (int j = 0; j < hf.rows; ++j) {
    for (int i = 0; i < hf.cols; ++i) {
      const double x = hf.origin_x_m + i * hf.cell_m, y = hf.origin_y_m + j * hf.cell_m;
      hf.heights_m[static_cast<std::size_t>(j) * hf.cols + i] =
          static_cast<float>(amp * std::sin(k * x) * std::cos(0.7 * k * y));
    }
  }
  PhysicsWorld physics(w, Pioneer(), MakePose(-8.0, 2.0, 0.0, 0, 0, 0.2));
  int samples = 0;
  double max_slope_seen = 0.0;
  for (int i = 0; i < static_cast<int>(12.0 / physics.step_s()); ++i) {
    physics.SetVelocityCommand(0.5, 0.05);
    physics.Step();
    if (i % 48 != 0) continue;
    const Eigen::Isometry3d T = physics.T_world_base();
    // Terrain normal from the plane through the four wheel footprints (the robot spans them).
    const double wb = physics.robot().wheels.wheelbase_m, tr = physics.robot().wheels.track_m;
    const Eigen::Vector3d c = T.translation();
    const Eigen::Vector3d fx = T.linear().col(0), fy = T.linear().col(1);
    auto ground = [&](double a, double b) {
      const Eigen::Vector3d p = c + a * fx + b * fy;
      return Eigen::Vector3d(p.x(), p.y(), hf.HeightAt(p.x(), p.y()));
    };
    const Eigen::Vector3d fl = ground(wb / 2, tr / 2), fr = ground(wb / 2, -tr / 2);
    const Eigen::Vector3d rl = ground(-wb / 2, tr / 2), rr = ground(-wb / 2, -tr / 2);
    const Eigen::Vector3d normal = (fl - rr).cross(fr - rl).normalized() * -1.0;
    const Eigen::Vector3d n = normal.z() < 0 ? -normal : normal;
    const Eigen::Vector3d up = T.linear().col(2);
    EXPECT_LT(std::acos(std::clamp(up.dot(n), -1.0, 1.0)), 0.035) << "at t=" << physics.time_s();
    EXPECT_NEAR(c.z(), hf.HeightAt(c.x(), c.y()), 0.03) << "at t=" << physics.time_s();
    max_slope_seen = std::max(max_slope_seen, std::acos(n.z()));
    ++samples;
  }
  EXPECT_GT(samples, 50);
  EXPECT_GT(max_slope_seen, 0.1);  // the test really went over slopes
}

TEST(PhysicsWorldTest, IdenticalRunsAreBitIdentical) {
  WorldDescription w = FlatWorld();
  w.shapes.push_back(Box(Eigen::Vector3d(2.5, 0.5, 0.5), Eigen::Vector3d(0.3, 0.3, 0.5)));
  auto run = [&]() {
    PhysicsWorld physics(w, Pioneer(), MakePose(0.0, 0.0, 0.0, 0, 0, 0.1));
    std::vector<double> out;
    for (int i = 0; i < 4 * 240; ++i) {
      physics.SetVelocityCommand(0.6, std::sin(i * 0.01));
      physics.Step();
    }
    const Eigen::Isometry3d T = physics.T_world_base();
    out.assign(T.matrix().data(), T.matrix().data() + 16);
    for (int k = 0; k < PhysicsWorld::kNumWheels; ++k) out.push_back(physics.wheel_angle_rad(k));
    return out;
  };
  const std::vector<double> a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;  // exact, not near
}

TEST(PhysicsWorldTest, TeleportPutsTheRobotDownAtRestAndTheEncodersNeverSeeIt) {
  WorldDescription w = FlatWorld();
  const double deck_top_m = 1.0;
  w.shapes.push_back(Box(Eigen::Vector3d(8.0, 5.0, deck_top_m - 0.1), Eigen::Vector3d(2.0, 2.0, 0.1)));
  PhysicsWorld physics(w, Pioneer(), MakePose(0.0, 0.0, 0.0, 0, 0, 0));
  Drive(physics, 0.6, 0.0, 2.0);
  ASSERT_GT(physics.linear_velocity_world_mps().norm(), 0.5);  // it was really moving
  std::array<double, PhysicsWorld::kNumWheels> angles_before{};
  for (int k = 0; k < PhysicsWorld::kNumWheels; ++k) angles_before[k] = physics.wheel_angle_rad(k);
  const double time_before_s = physics.time_s();

  // On flat ground away from the deck; the roll and pitch of the target are ignored.
  physics.Teleport(MakePose(-6.0, 4.0, 0.0, 0.4, 0.2, 2.0));
  Eigen::Isometry3d T = physics.T_world_base();
  EXPECT_NEAR(T.translation().x(), -6.0, 1e-9);
  EXPECT_NEAR(T.translation().y(), 4.0, 1e-9);
  EXPECT_NEAR(T.translation().z(), 0.013, 0.002);  // put down 1 cm above the unloaded tyres, as at the start
  EXPECT_NEAR(Yaw(T), 2.0, 1e-9);
  EXPECT_NEAR(RpyFromRotation(T.linear()).roll_rad, 0.0, 1e-9);  // attitude from the ground, not the target
  EXPECT_EQ(physics.linear_velocity_world_mps().norm(), 0.0);
  EXPECT_EQ(physics.angular_velocity_world_rps().norm(), 0.0);
  EXPECT_EQ(physics.time_s(), time_before_s);
  for (int k = 0; k < PhysicsWorld::kNumWheels; ++k) EXPECT_EQ(physics.wheel_angle_rad(k), angles_before[k]) << k;

  // With no command it stays where it was put; the wheels barely turn while it drops the last centimetre.
  Drive(physics, 0.0, 0.0, 1.0);
  T = physics.T_world_base();
  EXPECT_NEAR(T.translation().x(), -6.0, 0.01);
  EXPECT_NEAR(T.translation().y(), 4.0, 0.01);
  EXPECT_NEAR(T.translation().z(), 0.0, 0.003);
  EXPECT_LT(physics.linear_velocity_world_mps().norm(), 0.01);
  for (int k = 0; k < PhysicsWorld::kNumWheels; ++k)
    EXPECT_NEAR(physics.wheel_angle_rad(k), angles_before[k], 0.05) << k;

  // A z at the deck's top picks the deck; and the robot drives on from there.
  physics.Teleport(MakePose(8.0, 5.0, deck_top_m, 0, 0, 0.0));
  EXPECT_NEAR(physics.T_world_base().translation().z(), deck_top_m + 0.013, 0.002);
  Drive(physics, 0.4, 0.0, 2.0);
  T = physics.T_world_base();
  EXPECT_NEAR(T.translation().z(), deck_top_m, 0.003);
  EXPECT_GT(T.translation().x(), 8.4);
  EXPECT_THROW(physics.Teleport(MakePose(std::nan(""), 0, 0, 0, 0, 0)), std::invalid_argument);
}

TEST(PhysicsWorldTest, RejectsTooLowStepRate) {
  const WorldDescription w = FlatWorld(4.0);
  EXPECT_THROW(PhysicsWorld(w, RobotDescription{}, Eigen::Isometry3d::Identity(), 100.0), std::invalid_argument);
  PhysicsWorld fast(w, RobotDescription{}, Eigen::Isometry3d::Identity(), 480.0);
  EXPECT_DOUBLE_EQ(fast.step_s(), 1.0 / 480.0);
}

// A walking person is a kinematic body: walking into the parked robot it pushes it along its route and is
// never stopped; a person who passes beside the robot does not touch it; without people nothing moves.
TEST(PhysicsWorldTest, WalkingPersonBumpsTheRobotAside) {
  WorldDescription world = FlatWorld();
  WalkingPerson walker;
  walker.name = "walker";
  walker.route_m = {{3.0, 0.0}, {-6.0, 0.0}};  // straight through the robot at the origin, westwards
  walker.speed_mps = 0.5;
  walker.body = PersonBody(1.75, 0, 0, 0);
  world.people.push_back(walker);
  PhysicsWorld physics(world, Pioneer(), MakePose(0, 0, 0, 0, 0, 0));
  bool touched = false;
  for (int i = 0; i < static_cast<int>(8.0 / physics.step_s()); ++i) {
    physics.SetVelocityCommand(0.0, 0.0);
    physics.Step();
    touched = touched || physics.in_contact_with_person();
  }
  EXPECT_TRUE(touched);
  EXPECT_FALSE(physics.in_contact_with_obstacle());
  // At t = 8 s the person is at x = -1: the robot was shoved west ahead of it (or aside, after a while).
  EXPECT_LT(physics.T_world_base().translation().x(), -0.3);

  WorldDescription beside = FlatWorld();
  walker.route_m = {{3.0, 1.5}, {-6.0, 1.5}};
  beside.people.push_back(walker);
  PhysicsWorld quiet(beside, Pioneer(), MakePose(0, 0, 0, 0, 0, 0));
  const Eigen::Vector3d start = quiet.T_world_base().translation();
  bool quiet_touched = false;
  for (int i = 0; i < static_cast<int>(8.0 / quiet.step_s()); ++i) {
    quiet.SetVelocityCommand(0.0, 0.0);
    quiet.Step();
    quiet_touched = quiet_touched || quiet.in_contact_with_person();
  }
  EXPECT_FALSE(quiet_touched);
  EXPECT_LT((quiet.T_world_base().translation() - start).norm(), 1e-3);
}

}  // namespace
}  // namespace simloc::sim
