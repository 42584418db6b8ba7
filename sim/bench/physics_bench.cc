// Physics speed benchmark: synthetic campus world and a timed drive (see physics_bench.h).
#include "sim/bench/physics_bench.h"

#include <chrono>
#include <ctime>
#include <cmath>
#include <random>

#include "localizer/common/pose.h"
#include "sim/bench/machine_load.h"
#include "sim/physics/physics_world.h"

namespace simloc::sim {

WorldDescription MakeCampusLikeWorld(int objects, uint32_t seed) {
  WorldDescription w;
  w.name = "campus_like";
  w.seed = seed;
  w.materials.push_back(Material{});
  Heightfield& hf = w.terrain;
  hf.cols = 801;
  hf.rows = 601;
  hf.cell_m = 0.25;
  hf.origin_x_m = -100.0;
  hf.origin_y_m = -75.0;
  hf.heights_m.resize(static_cast<std::size_t>(hf.cols) * hf.rows);
  for (int j = 0; j < hf.rows; ++j) {
    for (int i = 0; i < hf.cols; ++i) {
      const double x = hf.origin_x_m + i * hf.cell_m, y = hf.origin_y_m + j * hf.cell_m;
      hf.heights_m[static_cast<std::size_t>(j) * hf.cols + i] =
          static_cast<float>(1.5 * std::sin(x / 23.0) * std::cos(y / 17.0) + 0.3 * std::sin(x / 5.0 + y / 7.0));
    }
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-95.0, 95.0), uy(-70.0, 70.0), u01(0.0, 1.0);
  for (int k = 0; k < objects; ++k) {
    double x = ux(rng), y = uy(rng);
    if (std::hypot(x, y) < 12.0) x += 25.0;  // keep the start area free
    const double ground = hf.HeightAt(x, y);
    WorldObject obj;
    obj.first_shape = static_cast<int>(w.shapes.size());
    const double kind = u01(rng);
    if (kind < 0.6) {  // tree: trunk and crown
      obj.kind = "tree";
      Shape trunk;
      trunk.kind = ShapeKind::kCylinder;
      trunk.radius_m = 0.15 + 0.2 * u01(rng);
      trunk.half_height_m = 1.5;
      trunk.T_world_shape = MakePose(x, y, ground + 1.4, 0, 0, 0);
      Shape crown;
      crown.kind = ShapeKind::kSphere;
      crown.radius_m = 1.5 + u01(rng);
      crown.T_world_shape = MakePose(x, y, ground + 3.0 + crown.radius_m, 0, 0, 0);
      w.shapes.push_back(trunk);
      w.shapes.push_back(crown);
    } else if (kind < 0.8) {  // building
      obj.kind = "building";
      Shape b;
      b.kind = ShapeKind::kBox;
      b.half_extents_m = Eigen::Vector3d(3.0 + 5.0 * u01(rng), 3.0 + 5.0 * u01(rng), 4.0);
      b.T_world_shape = MakePose(x, y, ground + 3.5, 0, 0, 2.0 * u01(rng));
      w.shapes.push_back(b);
    } else {  // pole with a capsule lamp
      obj.kind = "pole";
      Shape p;
      p.kind = ShapeKind::kCylinder;
      p.radius_m = 0.08;
      p.half_height_m = 2.0;
      p.T_world_shape = MakePose(x, y, ground + 1.9, 0, 0, 0);
      Shape lamp;
      lamp.kind = ShapeKind::kCapsule;
      lamp.radius_m = 0.15;
      lamp.half_height_m = 0.3;
      lamp.T_world_shape = MakePose(x, y, ground + 4.2, 1.5707963, 0, 0);
      w.shapes.push_back(p);
      w.shapes.push_back(lamp);
    }
    obj.num_shapes = static_cast<int>(w.shapes.size()) - obj.first_shape;
    obj.name = obj.kind + std::to_string(k);
    for (int s = obj.first_shape; s < obj.first_shape + obj.num_shapes; ++s) w.shapes[s].object = k;
    w.objects.push_back(obj);
  }
  return w;
}

PhysicsBenchResult RunPhysicsBench(const WorldDescription& world, double sim_seconds, const RobotDescription& robot,
                                   double step_hz) {
  // Start on the first path (paths are kept free of obstacles), facing along it; else at the origin.
  Eigen::Isometry3d start_pose = MakePose(0.0, 0.0, 0.0, 0, 0, 0);
  if (!world.paths.empty() && world.paths.front().points_m.size() >= 2) {
    const Eigen::Vector2d a = world.paths.front().points_m[0], b = world.paths.front().points_m[1];
    start_pose = MakePose(a.x(), a.y(), 0.0, 0, 0, std::atan2(b.y() - a.y(), b.x() - a.x()));
  }
  PhysicsWorld physics(world, robot, start_pose, step_hz);
  const Eigen::Vector3d start = physics.T_world_base().translation();
  const int steps = static_cast<int>(std::lround(sim_seconds * step_hz));
  const double cpu0 = ThreadCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    const double t = physics.time_s();
    physics.SetVelocityCommand(0.6, 0.4 * std::sin(0.3 * t));
    physics.Step();
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double cpu1 = ThreadCpuSeconds();
  PhysicsBenchResult r;
  r.sim_seconds = physics.time_s();
  r.wall_seconds = std::chrono::duration<double>(t1 - t0).count();
  r.steps_per_s = steps / std::max(r.wall_seconds, 1e-9);
  r.real_time_factor = r.sim_seconds / std::max(r.wall_seconds, 1e-9);
  r.cpu_seconds = cpu1 - cpu0;
  r.cpu_real_time_factor = r.sim_seconds / std::max(r.cpu_seconds, 1e-9);
  r.shapes = static_cast<int>(world.shapes.size());
  r.terrain_samples = world.terrain.cols * world.terrain.rows;
  r.distance_m = (physics.T_world_base().translation() - start).norm();
  return r;
}

}  // namespace simloc::sim
