// PhysicsWorld implementation. The robot is one Bullet rigid body (the chassis box, carrying the wheels' mass)
// plus four wheel models in the style of btRaycastVehicle: each wheel casts a ray along the chassis' down axis,
// a stiff spring-damper (the pneumatic tyre) gives the normal load, and a small contact solver computes Coulomb
// friction impulses (friction circle, mu * load) that try to make the contact patch move with the wheel surface.
// Each wheel has its own spin state driven by a torque-limited speed motor and braked by the friction reaction,
// so longitudinal slip (wheels spinning against a wall, skid-steer scrub while turning) shows up in the encoder
// angles. Lateral slip is what lets a skid-steer robot turn at all. The chassis box collides with obstacles and,
// when high-centred, with the terrain through ordinary Bullet contacts.
//
// Why not four hinge-motor wheel bodies: the same behaviour costs 5 bodies, 4 joints and 4 cylinder-vs-terrain
// GJK manifolds per step (about 70x real time here); this model needs 4 short rays and a 2x2 solve per wheel and
// runs several hundred times faster than real time. Why not btRaycastVehicle: it derives wheel spin from ground
// speed (encoders would never see slip) and its bilateral side-friction barely lets a skid-steer robot turn.
//
// The friction is computed before the Bullet step from the velocity the step will integrate (gravity and tyre
// forces included) and applied as forces inside it, so a robot parked on a slope does not creep.
#include "sim/physics/physics_world.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/physics/internal/physics_terrain.h"
#include "sim/world/walking_people.h"

namespace simloc::sim {
namespace {

constexpr double kGravityMps2 = 9.81;
// Collision groups: the chassis and the wheel rays see terrain and obstacles; rays never see the chassis.
constexpr int kGroupTerrain = 1 << 6;
constexpr int kGroupObstacle = 1 << 7;
constexpr int kGroupRobot = 1 << 8;
constexpr int kGroupPerson = 1 << 9;  // walking people: kinematic, bump the chassis; the wheel rays do not see them

constexpr double kTyreStaticDeflectionM = 0.003;  // tyre compression under the static load
constexpr double kTyreDampingRatio = 0.8;
constexpr double kWheelDroopM = 0.05;             // how far below its rest position a wheel still finds ground
constexpr int kFrictionIterations = 8;
constexpr std::array<double, 5> kTyreRayOffsets = {0.0, 0.35, -0.35, 0.7, -0.7};  // of the radius
constexpr double kObstacleFriction = 0.5;
constexpr double kChassisFriction = 1.0;  // Bullet multiplies: 0.5 against obstacles (a bumper on a wall)
constexpr double kTerrainFriction = 0.8;
constexpr double kObstacleContactDistanceM = 0.002;

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btTransform ToBt(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  return btTransform(basis, ToBt(Eigen::Vector3d(T.translation())));
}

Eigen::Isometry3d ToEigen(const btTransform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const btMatrix3x3& b = t.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = b[r][c];
  }
  T.translation() = ToEigen(t.getOrigin());
  return T;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Wheel rays see terrain and obstacles, never the robot itself.
struct WheelRayCallback : btCollisionWorld::ClosestRayResultCallback {
  WheelRayCallback(const btVector3& from, const btVector3& to) : ClosestRayResultCallback(from, to) {
    m_collisionFilterGroup = kGroupRobot;
    m_collisionFilterMask = kGroupTerrain | kGroupObstacle;
  }
};

struct WheelState {
  Eigen::Vector3d hub_base_m = Eigen::Vector3d::Zero();  // hub centre in the base frame at rest
  bool left = true;
  double spin_rps = 0.0;        // positive = rolling forward
  double angle_rad = 0.0;
  double target_rps = 0.0;
  int saturation = 0;            // 0: the motor holds target_rps; +1/-1: it pushes at +/- its torque limit
};

}  // namespace

struct PhysicsWorld::Impl {
  RobotDescription robot;
  double step_s = 1.0 / 240.0;
  double time_s = 0.0;
  int64_t steps = 0;

  // Bullet objects, in construction order (destroyed in reverse).
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::unique_ptr<internal::TerrainShape> terrain;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;
  std::unique_ptr<btRigidBody> chassis;
  // Walking people (WorldDescription::people): one kinematic capsule each, moved to their pose every step.
  std::vector<WalkingPerson> people;
  Heightfield people_terrain;  // a copy, only when there are people
  std::vector<std::unique_ptr<btRigidBody>> person_bodies;
  std::vector<double> person_capsule_z_m;  // capsule centre above the feet
  bool person_contact = false;

  // Robot model constants derived from the description.
  double mass_kg = 0.0;
  Eigen::Vector3d base_in_chassis_m = Eigen::Vector3d::Zero();  // base origin in the chassis (COM) frame
  double wheel_inertia_kgm2 = 0.0;
  double tyre_stiffness_npm = 0.0;
  double tyre_damping_nspm = 0.0;
  double max_wheel_speed_rps = 0.0;
  std::array<WheelState, kNumWheels> wheels;
  double cmd_left_rps = 0.0, cmd_right_rps = 0.0;

  Eigen::Vector3d last_velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();
  bool obstacle_contact = false;

  void BuildWorld(const WorldDescription& world_desc);
  void BuildRobot(const Eigen::Isometry3d& T_world_base_start);
  // The chassis pose that puts the robot down at the target's x, y and yaw on whatever lies below it (z picks
  // the level: a z below the terrain means the ground), tilted to its four wheel contacts and a little above.
  Eigen::Isometry3d ChassisPoseOnGround(const Eigen::Isometry3d& T_world_base_target) const;
  void AddStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& pose, double friction, int group);
  void ApplyWheelForces();
  void StepOnce();
  void UpdateObstacleContact();
  void PlacePeople(double t_s);

  Eigen::Isometry3d T_world_chassis() const { return ToEigen(chassis->getWorldTransform()); }
  Eigen::Vector3d BaseVelocity() const {
    const Eigen::Isometry3d T = T_world_chassis();
    const Eigen::Vector3d r = T.linear() * base_in_chassis_m;
    return ToEigen(chassis->getLinearVelocity()) + ToEigen(chassis->getAngularVelocity()).cross(r);
  }
};

void PhysicsWorld::Impl::AddStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                                   double friction, int group) {
  auto motion = std::make_unique<btDefaultMotionState>(pose);
  btRigidBody::btRigidBodyConstructionInfo info(0.0, motion.get(), shape.get(), btVector3(0, 0, 0));
  info.m_friction = friction;
  auto body = std::make_unique<btRigidBody>(info);
  world->addRigidBody(body.get(), group, kGroupRobot);
  shapes.push_back(std::move(shape));
  motion_states.push_back(std::move(motion));
  static_bodies.push_back(std::move(body));
}

void PhysicsWorld::Impl::BuildWorld(const WorldDescription& wd) {
  collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher = std::make_unique<btCollisionDispatcher>(collision_config.get());
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(),
                                                    collision_config.get());
  world->setGravity(btVector3(0, 0, -kGravityMps2));
  // Only the chassis moves; static AABBs never change.
  world->setForceUpdateAllAabbs(false);

  const Heightfield& hf = wd.terrain;
  if (hf.cols != 0 || hf.rows != 0 || !hf.heights_m.empty()) {
    terrain = internal::MakeTerrainShape(hf);
    auto motion = std::make_unique<btDefaultMotionState>(terrain->T_world_shape);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, motion.get(), terrain->shape.get(), btVector3(0, 0, 0));
    info.m_friction = kTerrainFriction;
    auto body = std::make_unique<btRigidBody>(info);
    world->addRigidBody(body.get(), kGroupTerrain, kGroupRobot);
    motion_states.push_back(std::move(motion));
    static_bodies.push_back(std::move(body));
  }

  for (const Shape& s : wd.shapes) {
    std::unique_ptr<btCollisionShape> shape;
    switch (s.kind) {
      case ShapeKind::kBox: shape = std::make_unique<btBoxShape>(ToBt(s.half_extents_m)); break;
      case ShapeKind::kCylinder:
        shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius_m, s.radius_m, s.half_height_m));
        break;
      case ShapeKind::kSphere: shape = std::make_unique<btSphereShape>(s.radius_m); break;
      case ShapeKind::kCapsule: shape = std::make_unique<btCapsuleShapeZ>(s.radius_m, 2.0 * s.half_height_m); break;
    }
    AddStatic(std::move(shape), ToBt(s.T_world_shape), kObstacleFriction, kGroupObstacle);
  }

  // People: a capsule about each body (a quarter of the height across, from the ankles to the top of the head),
  // kinematic, so it pushes the robot and is never pushed; placed at t = 0 here and before every step after.
  if (!wd.people.empty()) {
    people = wd.people;
    people_terrain = wd.terrain;
  }
  for (const WalkingPerson& p : people) {
    const double radius = 0.125 * p.height_m, bottom = 0.05 * p.height_m;
    const double straight = std::max(0.0, p.height_m - bottom - 2.0 * radius);
    auto shape = std::make_unique<btCapsuleShapeZ>(radius, straight);
    person_capsule_z_m.push_back(bottom + radius + 0.5 * straight);
    auto motion = std::make_unique<btDefaultMotionState>(btTransform::getIdentity());
    btRigidBody::btRigidBodyConstructionInfo info(0.0, motion.get(), shape.get(), btVector3(0, 0, 0));
    info.m_friction = kObstacleFriction;
    auto body = std::make_unique<btRigidBody>(info);
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    body->setActivationState(DISABLE_DEACTIVATION);
    world->addRigidBody(body.get(), kGroupPerson, kGroupRobot);
    shapes.push_back(std::move(shape));
    motion_states.push_back(std::move(motion));
    person_bodies.push_back(std::move(body));
  }
  PlacePeople(0.0);
}

void PhysicsWorld::Impl::PlacePeople(double t_s) {
  for (std::size_t i = 0; i < people.size(); ++i) {
    Eigen::Isometry3d T = PersonStateAt(people[i], people_terrain, t_s).T_world_person;
    T.translation().z() += person_capsule_z_m[i];
    const btTransform pose = ToBt(T);
    person_bodies[i]->getMotionState()->setWorldTransform(pose);
    if (t_s == 0.0) {
      person_bodies[i]->setWorldTransform(pose);
      person_bodies[i]->setInterpolationWorldTransform(pose);
    }
  }
}

void PhysicsWorld::Impl::BuildRobot(const Eigen::Isometry3d& T_world_base_start) {
  const BodyParams& body = robot.body;
  const WheelParams& wp = robot.wheels;
  mass_kg = body.mass_kg + kNumWheels * wp.mass_kg;
  // The chassis body frame is the box centre; the base frame sits below it on the wheel-contact plane.
  const double chassis_centre_above_base = body.ground_clearance_m + 0.5 * body.size_m.z();
  base_in_chassis_m = Eigen::Vector3d(0, 0, -chassis_centre_above_base);
  wheel_inertia_kgm2 = 0.5 * wp.mass_kg * wp.radius_m * wp.radius_m;
  const double static_load_n = mass_kg * kGravityMps2 / kNumWheels;
  tyre_stiffness_npm = static_load_n / kTyreStaticDeflectionM;
  tyre_damping_nspm = 2.0 * kTyreDampingRatio * std::sqrt(tyre_stiffness_npm * mass_kg / kNumWheels);
  max_wheel_speed_rps = robot.limits.max_speed_mps / wp.radius_m;

  for (int w = 0; w < kNumWheels; ++w) {
    WheelState& ws = wheels[w];
    const bool front = w < 2;
    ws.left = (w % 2) == 0;
    ws.hub_base_m = Eigen::Vector3d((front ? 0.5 : -0.5) * wp.wheelbase_m, (ws.left ? 0.5 : -0.5) * wp.track_m,
                                    wp.radius_m);
  }

  // Inertia of the box plus the wheels as point masses at their hubs (relative to the box centre).
  const Eigen::Vector3d& d = body.size_m;
  Eigen::Vector3d inertia(body.mass_kg / 12.0 * (d.y() * d.y() + d.z() * d.z()),
                          body.mass_kg / 12.0 * (d.x() * d.x() + d.z() * d.z()),
                          body.mass_kg / 12.0 * (d.x() * d.x() + d.y() * d.y()));
  for (const WheelState& ws : wheels) {
    const Eigen::Vector3d r = ws.hub_base_m + base_in_chassis_m;
    inertia += wp.mass_kg * Eigen::Vector3d(r.y() * r.y() + r.z() * r.z(), r.x() * r.x() + r.z() * r.z(),
                                            r.x() * r.x() + r.y() * r.y());
  }

  auto box = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(0.5 * d)));
  box->setMargin(0.01);

  auto motion = std::make_unique<btDefaultMotionState>(ToBt(ChassisPoseOnGround(T_world_base_start)));
  btRigidBody::btRigidBodyConstructionInfo info(mass_kg, motion.get(), box.get(), ToBt(inertia));
  info.m_friction = kChassisFriction;
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  chassis = std::make_unique<btRigidBody>(info);
  chassis->setActivationState(DISABLE_DEACTIVATION);
  world->addRigidBody(chassis.get(), kGroupRobot, kGroupTerrain | kGroupObstacle | kGroupPerson);
  shapes.push_back(std::move(box));
  motion_states.push_back(std::move(motion));
}

Eigen::Isometry3d PhysicsWorld::Impl::ChassisPoseOnGround(const Eigen::Isometry3d& T_world_base_target) const {
  // Place the robot on whatever lies below the target position: its four wheel contacts give height and tilt.
  const Eigen::Vector3d start = T_world_base_target.translation();
  const double yaw = std::atan2(T_world_base_target.linear()(1, 0), T_world_base_target.linear()(0, 0));
  const Eigen::Matrix3d R_yaw = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  double top_z = start.z() + 1.0;
  if (terrain) {
    // A start z below the terrain (e.g. 0 on a hill) means "on the ground"; higher z picks a bridge deck.
    btVector3 probe_from(start.x(), start.y(), 1e4), probe_to(start.x(), start.y(), -1e4);
    btCollisionWorld::ClosestRayResultCallback probe(probe_from, probe_to);
    probe.m_collisionFilterGroup = kGroupRobot;
    probe.m_collisionFilterMask = kGroupTerrain;
    world->rayTest(probe_from, probe_to, probe);
    if (probe.hasHit()) top_z = std::max(top_z, probe.m_hitPointWorld.z() + 1.0);
  }
  Eigen::Matrix<double, kNumWheels, 3> A;
  Eigen::Matrix<double, kNumWheels, 1> b;
  for (int w = 0; w < kNumWheels; ++w) {
    const Eigen::Vector3d xy = start + R_yaw * wheels[w].hub_base_m;
    const btVector3 from(xy.x(), xy.y(), top_z), to(xy.x(), xy.y(), top_z - 1e4);
    WheelRayCallback ray(from, to);
    world->rayTest(from, to, ray);
    const double z = ray.hasHit() ? ray.m_hitPointWorld.z() : start.z();
    A.row(w) << xy.x() - start.x(), xy.y() - start.y(), 1.0;
    b(w) = z;
  }
  const Eigen::Vector3d plane = A.colPivHouseholderQr().solve(b);  // z = a dx + b dy + c
  const Eigen::Vector3d normal = Eigen::Vector3d(-plane.x(), -plane.y(), 1.0).normalized();
  Eigen::Vector3d x_axis = R_yaw.col(0);
  x_axis = (x_axis - x_axis.dot(normal) * normal).normalized();
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.linear().col(0) = x_axis;
  T_world_base.linear().col(1) = normal.cross(x_axis);
  T_world_base.linear().col(2) = normal;
  // Start slightly above the ground with the tyres unloaded; settling brings the robot to rest.
  T_world_base.translation() = Eigen::Vector3d(start.x(), start.y(), plane.z()) + normal * (0.01 + kTyreStaticDeflectionM);
  Eigen::Isometry3d T_world_chassis = T_world_base;
  T_world_chassis.translation() = T_world_base * (-base_in_chassis_m);
  return T_world_chassis;
}

void PhysicsWorld::Impl::ApplyWheelForces() {
  const double dt = step_s;
  const WheelParams& wp = robot.wheels;
  const Eigen::Isometry3d T = T_world_chassis();
  const Eigen::Matrix3d& R = T.linear();
  const Eigen::Vector3d up = R.col(2);
  const Eigen::Vector3d com = T.translation();
  const Eigen::Vector3d v_com = ToEigen(chassis->getLinearVelocity());
  const Eigen::Vector3d w_com = ToEigen(chassis->getAngularVelocity());
  const btMatrix3x3& Ib = chassis->getInvInertiaTensorWorld();
  Eigen::Matrix3d I_inv;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) I_inv(r, c) = Ib[r][c];
  }
  const double inv_mass = 1.0 / mass_kg;

  struct Contact {
    Eigen::Vector3d r;       // contact point relative to the COM, world frame
    Eigen::Matrix<double, 3, 2> tangent;  // columns: wheel forward, wheel lateral (in the contact plane)
    Eigen::Matrix2d K;       // inverse effective mass of the chassis at the contact, tangent plane
    Eigen::Matrix2d K_inv;
    double max_impulse = 0;  // mu * load * dt
    Eigen::Vector2d impulse = Eigen::Vector2d::Zero();
    Eigen::Vector3d normal_force = Eigen::Vector3d::Zero();
  };
  std::array<Contact, kNumWheels> contacts;
  std::array<bool, kNumWheels> active{};
  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero(), torque_sum = Eigen::Vector3d::Zero();

  for (int w = 0; w < kNumWheels; ++w) {
    WheelState& ws = wheels[w];
    // The tyre is a circle in the wheel plane: rays at several offsets along the rolling direction find the
    // ground point that compresses it most, so a wheel rolls up onto a kerb or a ramp's edge instead of
    // meeting it as a wall. The tyre is unloaded at radius + static deflection, so it carries the static load
    // exactly at radius.
    const Eigen::Vector3d hub = T * (base_in_chassis_m + ws.hub_base_m);
    const double reach = 2.0 * wp.radius_m + kTyreStaticDeflectionM + kWheelDroopM;
    double compression = 0.0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = up;
    for (const double offset : kTyreRayOffsets) {
      const double dx = offset * wp.radius_m;
      const Eigen::Vector3d from = hub + R.col(0) * dx + up * wp.radius_m;
      const Eigen::Vector3d to = from - up * reach;
      WheelRayCallback ray(ToBt(from), ToBt(to));
      world->rayTest(ToBt(from), ToBt(to), ray);
      if (!ray.hasHit()) continue;
      const Eigen::Vector3d surface_normal = ToEigen(ray.m_hitNormalWorld).normalized();
      if (surface_normal.dot(up) < 0.1) continue;  // a near-vertical face is the chassis' business
      const double hub_to_ground = ray.m_closestHitFraction * reach - wp.radius_m;
      const double c = std::sqrt(wp.radius_m * wp.radius_m - dx * dx) + kTyreStaticDeflectionM - hub_to_ground;
      if (c <= compression) continue;
      compression = c;
      p = ToEigen(ray.m_hitPointWorld);
      // Off-centre contacts are edges: the tyre pushes back along the radius through the hub.
      n = offset == 0.0 ? surface_normal : Eigen::Vector3d(hub - p).normalized();
    }
    if (compression <= 0.0) continue;
    const Eigen::Vector3d r = p - com;
    // Compression rate from the chassis velocity at the contact (the ground is static): smooth even when the
    // deciding ray changes.
    const double rate = -(v_com + w_com.cross(r)).dot(n);
    const double load = std::max(0.0, tyre_stiffness_npm * compression + tyre_damping_nspm * rate);

    Contact& c = contacts[w];
    active[w] = true;
    c.r = r;
    c.normal_force = n * load;
    force_sum += c.normal_force;
    torque_sum += r.cross(c.normal_force);
    Eigen::Vector3d fwd = R.col(0) - R.col(0).dot(n) * n;
    fwd.normalize();
    c.tangent.col(0) = fwd;
    c.tangent.col(1) = n.cross(fwd);
    const Eigen::Matrix3d K = inv_mass * Eigen::Matrix3d::Identity() - Skew(r) * I_inv * Skew(r);
    c.K = c.tangent.transpose() * K * c.tangent;
    c.max_impulse = wp.friction * load * dt;
  }

  // Each wheel's motor either holds its speed set-point (the wheel is then kinematic for the contact) or is
  // saturated at its torque limit (the wheel is then a free body driven by that torque and braked by the ground,
  // solved implicitly with the friction). Start from last step's modes and switch until consistent.
  const double I_w = wheel_inertia_kgm2;
  const double tau_max = wp.max_torque_nm;
  std::array<double, kNumWheels> spin{};
  for (int pass = 0; pass < 4; ++pass) {
    // Velocity the Bullet step would integrate without friction: gravity and tyre loads included.
    Eigen::Vector3d v = v_com + dt * (Eigen::Vector3d(0, 0, -kGravityMps2) + inv_mass * force_sum);
    Eigen::Vector3d omega = w_com + dt * (I_inv * torque_sum);
    for (int w = 0; w < kNumWheels; ++w) {
      const WheelState& ws = wheels[w];
      spin[w] = ws.saturation == 0 ? ws.target_rps : ws.spin_rps + ws.saturation * tau_max * dt / I_w;
      Contact& c = contacts[w];
      c.impulse.setZero();
      if (!active[w]) continue;
      Eigen::Matrix2d K = c.K;
      if (ws.saturation != 0) K(0, 0) += wp.radius_m * wp.radius_m / I_w;  // the free wheel yields too
      c.K_inv = K.inverse();
    }
    for (int it = 0; it < kFrictionIterations; ++it) {
      for (int w = 0; w < kNumWheels; ++w) {
        if (!active[w]) continue;
        Contact& c = contacts[w];
        const Eigen::Vector3d v_point = v + omega.cross(c.r);
        Eigen::Vector2d slip = c.tangent.transpose() * v_point;
        slip.x() -= spin[w] * wp.radius_m;
        const Eigen::Vector2d old = c.impulse;
        c.impulse -= c.K_inv * slip;
        const double norm = c.impulse.norm();
        if (norm > c.max_impulse) c.impulse *= c.max_impulse / norm;
        const Eigen::Vector2d delta = c.impulse - old;
        const Eigen::Vector3d dJ = c.tangent * delta;
        v += inv_mass * dJ;
        omega += I_inv * c.r.cross(dJ);
        // The ground pushing the chassis forward pushes the tyre's bottom forward: it brakes the wheel.
        if (wheels[w].saturation != 0) spin[w] -= delta.x() * wp.radius_m / I_w;
      }
    }
    bool changed = false;
    for (int w = 0; w < kNumWheels; ++w) {
      WheelState& ws = wheels[w];
      const double ground_torque_nm = contacts[w].impulse.x() * wp.radius_m / dt;
      if (ws.saturation == 0) {
        const double needed_nm = I_w * (ws.target_rps - ws.spin_rps) / dt + ground_torque_nm;
        if (std::abs(needed_nm) > tau_max) {
          ws.saturation = needed_nm > 0 ? 1 : -1;
          changed = true;
        }
      } else if ((ws.target_rps - spin[w]) * ws.saturation < 0) {
        ws.saturation = 0;  // the full torque would overshoot the set-point: the motor can hold it
        changed = true;
      }
    }
    if (!changed) break;
  }

  for (int w = 0; w < kNumWheels; ++w) {
    WheelState& ws = wheels[w];
    ws.spin_rps = spin[w];
    if (!active[w]) continue;
    const Contact& c = contacts[w];
    const Eigen::Vector3d friction = c.tangent * c.impulse / dt;
    chassis->applyForce(ToBt(Eigen::Vector3d(c.normal_force + friction)), ToBt(c.r));
  }
}

void PhysicsWorld::Impl::UpdateObstacleContact() {
  obstacle_contact = false;
  person_contact = false;
  const int n = dispatcher->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    const btCollisionObject* other = a == chassis.get() ? b : (b == chassis.get() ? a : nullptr);
    if (other == nullptr || other->getBroadphaseHandle() == nullptr) continue;
    const int group = other->getBroadphaseHandle()->m_collisionFilterGroup;
    bool* flag = (group & kGroupObstacle) ? &obstacle_contact : (group & kGroupPerson) ? &person_contact : nullptr;
    if (flag == nullptr || *flag) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      if (m->getContactPoint(k).getDistance() < kObstacleContactDistanceM) {
        *flag = true;
        break;
      }
    }
  }
}

void PhysicsWorld::Impl::StepOnce() {
  const double max_delta_rps = robot.limits.max_accel_mps2 / robot.wheels.radius_m * step_s;
  for (WheelState& ws : wheels) {
    const double cmd = ws.left ? cmd_left_rps : cmd_right_rps;
    ws.target_rps += std::clamp(cmd - ws.target_rps, -max_delta_rps, max_delta_rps);
  }
  ApplyWheelForces();
  // maxSubSteps = 0: exactly one internal step of step_s, no interpolation or time accumulation.
  world->stepSimulation(step_s, 0);
  for (WheelState& ws : wheels) ws.angle_rad += ws.spin_rps * step_s;
  const Eigen::Vector3d v = BaseVelocity();
  acceleration_mps2 = (v - last_velocity_mps) / step_s;
  last_velocity_mps = v;
  UpdateObstacleContact();
}

PhysicsWorld::PhysicsWorld(const WorldDescription& world, const RobotDescription& robot,
                           const Eigen::Isometry3d& T_world_base_start, double step_hz)
    : impl_(std::make_unique<Impl>()) {
  if (!(step_hz >= 240.0) || !std::isfinite(step_hz)) {
    throw std::invalid_argument("PhysicsWorld: step_hz must be >= 240");
  }
  impl_->robot = robot;
  impl_->step_s = 1.0 / step_hz;
  impl_->BuildWorld(world);
  impl_->BuildRobot(T_world_base_start);

  // Settle: let the robot drop onto its tyres and come to rest, then start the clock and the encoders at zero.
  constexpr double kMinSettleS = 0.3, kMaxSettleS = 3.0;
  for (double t = 0.0; t < kMaxSettleS; t += impl_->step_s) {
    impl_->StepOnce();
    if (t >= kMinSettleS && impl_->chassis->getLinearVelocity().length() < 1e-3 &&
        impl_->chassis->getAngularVelocity().length() < 1e-3) {
      break;
    }
  }
  for (WheelState& ws : impl_->wheels) ws.angle_rad = 0.0;
  impl_->acceleration_mps2.setZero();
  impl_->time_s = 0.0;
  impl_->steps = 0;
}

PhysicsWorld::~PhysicsWorld() {
  if (impl_ && impl_->world) {
    if (impl_->chassis) impl_->world->removeRigidBody(impl_->chassis.get());
    for (auto& b : impl_->static_bodies) impl_->world->removeRigidBody(b.get());
    for (auto& b : impl_->person_bodies) impl_->world->removeRigidBody(b.get());
  }
}

void PhysicsWorld::SetWheelSpeedCommand(double left_rps, double right_rps) {
  const double lim = impl_->max_wheel_speed_rps;
  impl_->cmd_left_rps = std::isfinite(left_rps) ? std::clamp(left_rps, -lim, lim) : 0.0;
  impl_->cmd_right_rps = std::isfinite(right_rps) ? std::clamp(right_rps, -lim, lim) : 0.0;
}

void PhysicsWorld::SetVelocityCommand(double v_mps, double omega_rps) {
  const DriveLimits& lim = impl_->robot.limits;
  const WheelParams& wp = impl_->robot.wheels;
  if (!std::isfinite(v_mps)) v_mps = 0.0;
  if (!std::isfinite(omega_rps)) omega_rps = 0.0;
  v_mps = std::clamp(v_mps, -lim.max_speed_mps, lim.max_speed_mps);
  omega_rps = std::clamp(omega_rps, -lim.max_yaw_rate_rps, lim.max_yaw_rate_rps);
  double left_mps = v_mps - 0.5 * wp.track_m * omega_rps;
  double right_mps = v_mps + 0.5 * wp.track_m * omega_rps;
  // A wheel over the speed limit slows both, keeping the commanded curvature.
  const double peak = std::max(std::abs(left_mps), std::abs(right_mps));
  if (peak > lim.max_speed_mps) {
    left_mps *= lim.max_speed_mps / peak;
    right_mps *= lim.max_speed_mps / peak;
  }
  SetWheelSpeedCommand(left_mps / wp.radius_m, right_mps / wp.radius_m);
}

void PhysicsWorld::Teleport(const Eigen::Isometry3d& T_world_base_target) {
  if (!T_world_base_target.matrix().allFinite()) throw std::invalid_argument("PhysicsWorld::Teleport: pose not finite");
  Impl& m = *impl_;
  const btTransform T_world_chassis = ToBt(m.ChassisPoseOnGround(T_world_base_target));
  m.chassis->setWorldTransform(T_world_chassis);
  m.chassis->setInterpolationWorldTransform(T_world_chassis);
  m.chassis->getMotionState()->setWorldTransform(T_world_chassis);
  const btVector3 zero(0, 0, 0);
  m.chassis->setLinearVelocity(zero);
  m.chassis->setAngularVelocity(zero);
  m.chassis->setInterpolationLinearVelocity(zero);
  m.chassis->setInterpolationAngularVelocity(zero);
  m.chassis->clearForces();
  // Contacts cached at the old place would push the chassis in the first step at the new one.
  m.world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(m.chassis->getBroadphaseHandle(),
                                                                          m.dispatcher.get());
  m.world->updateSingleAabb(m.chassis.get());
  // The wheels stop with the chassis, but keep their angles: the encoders count on and never see the jump.
  for (WheelState& ws : m.wheels) {
    ws.spin_rps = 0.0;
    ws.target_rps = 0.0;
    ws.saturation = 0;
  }
  m.last_velocity_mps.setZero();
  m.acceleration_mps2.setZero();
  m.obstacle_contact = false;
}

void PhysicsWorld::Step() {
  // The people where they are at the end of this step; Bullet takes their velocity from the move.
  if (!impl_->people.empty()) impl_->PlacePeople(static_cast<double>(impl_->steps + 1) * impl_->step_s);
  impl_->StepOnce();
  ++impl_->steps;
  impl_->time_s = static_cast<double>(impl_->steps) * impl_->step_s;
}

double PhysicsWorld::time_s() const { return impl_->time_s; }
double PhysicsWorld::step_s() const { return impl_->step_s; }

Eigen::Isometry3d PhysicsWorld::T_world_base() const {
  Eigen::Isometry3d T = impl_->T_world_chassis();
  T.translation() = T * impl_->base_in_chassis_m;
  return T;
}

Eigen::Vector3d PhysicsWorld::linear_velocity_world_mps() const { return impl_->BaseVelocity(); }

Eigen::Vector3d PhysicsWorld::angular_velocity_world_rps() const {
  return ToEigen(impl_->chassis->getAngularVelocity());
}

Eigen::Vector3d PhysicsWorld::linear_acceleration_world_mps2() const { return impl_->acceleration_mps2; }

double PhysicsWorld::wheel_angle_rad(int wheel) const {
  if (wheel < 0 || wheel >= kNumWheels) throw std::out_of_range("PhysicsWorld::wheel_angle_rad: wheel index");
  return impl_->wheels[wheel].angle_rad;
}

bool PhysicsWorld::in_contact_with_obstacle() const { return impl_->obstacle_contact; }
bool PhysicsWorld::in_contact_with_person() const { return impl_->person_contact; }

const RobotDescription& PhysicsWorld::robot() const { return impl_->robot; }

BulletBuildInfo BulletBuild() {
#ifdef BT_USE_DOUBLE_PRECISION
  return {BT_BULLET_VERSION, true};
#else
  return {BT_BULLET_VERSION, false};
#endif
}

}  // namespace simloc::sim
