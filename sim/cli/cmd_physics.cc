// `simloc bench physics`: the physics real-time factor (robot driving on a campus-sized world, one thread).
// Without --world it uses the synthetic campus-like world of sim/internal/physics_bench.h, so the figure is
// comparable across machines and independent of the world files.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/cli/commands.h"
#include "sim/common/data_paths.h"
#include "sim/bench/physics_bench.h"
#include "sim/robot/robot_loader.h"
#include "sim/world/world_loader.h"

namespace simloc::cli {
namespace {

struct PhysicsBenchOptions {
  std::string world;  // empty: synthetic campus-like world
  std::string robot = "pioneer2at";
  double seconds = 30.0;
  double step_hz = 240.0;
  int objects = 300;
  bool json = false;
};

void BenchPhysics(const PhysicsBenchOptions& o) {
  if (!(o.seconds > 0.0)) throw InputError("", 0, "--seconds", "must be positive");
  if (!(o.step_hz >= 240.0)) throw InputError("", 0, "--step-hz", "must be >= 240");
  const sim::RobotDescription robot =
      sim::LoadRobot(sim::ResolveDataFile(o.robot, "robots", std::filesystem::current_path()));
  sim::WorldDescription world;
  std::string world_name = "synthetic campus-like (" + std::to_string(o.objects) + " objects)";
  if (o.world.empty()) {
    if (o.objects < 0) throw InputError("", 0, "--objects", "must not be negative");
    world = sim::MakeCampusLikeWorld(o.objects, 1);
  } else {
    const std::filesystem::path file = sim::ResolveDataFile(o.world, "worlds", std::filesystem::current_path());
    world = sim::LoadWorld(file);
    world_name = file.string();
  }
  const sim::PhysicsBenchResult r = sim::RunPhysicsBench(world, o.seconds, robot, o.step_hz);
  const nlohmann::json j = {{"world", world_name},
                            {"shapes", r.shapes},
                            {"terrain_samples", r.terrain_samples},
                            {"step_hz", o.step_hz},
                            {"sim_seconds", r.sim_seconds},
                            {"wall_seconds", r.wall_seconds},
                            {"cpu_seconds", r.cpu_seconds},
                            {"steps_per_s", r.steps_per_s},
                            {"real_time_factor", r.real_time_factor},
                            {"cpu_real_time_factor", r.cpu_real_time_factor},
                            {"distance_m", r.distance_m}};
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("world:      %s, %d shapes, %d terrain samples\n", world_name.c_str(), r.shapes, r.terrain_samples);
  std::printf("simulated:  %.1f s at %.0f Hz, robot moved %.1f m\n", r.sim_seconds, o.step_hz, r.distance_m);
  std::printf("steps/s:    %.0f (wall %.3f s, thread CPU %.3f s)\n", r.steps_per_s, r.wall_seconds, r.cpu_seconds);
  std::printf("real time:  %.1fx (wall clock), %.1fx (thread CPU)\n", r.real_time_factor, r.cpu_real_time_factor);
}

}  // namespace

void RegisterPhysicsCommands(CLI::App& /*app*/, CLI::App& bench, CliContext& /*ctx*/) {
  auto o = std::make_shared<PhysicsBenchOptions>();
  CLI::App* b = bench.add_subcommand("physics", "Physics real-time factor: the robot driving on a campus-sized world");
  b->add_option("--world", o->world, "World name or file (default: a synthetic campus-sized world)");
  b->add_option("--robot", o->robot, "Robot name or file (default pioneer2at)");
  b->add_option("--seconds", o->seconds, "Simulated seconds (default 30)");
  b->add_option("--step-hz", o->step_hz, "Physics rate (default 240, at least 240)");
  b->add_option("--objects", o->objects, "Objects in the synthetic world (default 300)");
  b->add_flag("--json", o->json, "Machine-readable output");
  b->callback([o] { BenchPhysics(*o); });
}

}  // namespace simloc::cli
