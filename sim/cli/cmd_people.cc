// `simloc bench people`: the laser's ray casting with walking people beside the static grid, against the static
// caster alone, in one run (sim/bench/people_bench.h).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/bench/people_bench.h"
#include "sim/cli/bench_report.h"
#include "sim/cli/commands.h"
#include "sim/common/data_paths.h"
#include "sim/world/world_loader.h"

namespace simloc::cli {
namespace {

struct PeopleBenchOptions {
  std::string world = "campus_people";
  int fans = 400;
  double seconds = 1.0;
  bool json = false;
};

void BenchPeople(const PeopleBenchOptions& o) {
  const std::filesystem::path file = sim::ResolveDataFile(o.world, "worlds", std::filesystem::current_path());
  const sim::WorldDescription world = sim::LoadWorld(file);
  sim::PeopleBenchParams params;
  params.fans = o.fans;
  params.min_seconds = o.seconds;
  const sim::PeopleBenchResult r = sim::RunPeopleBench(world, params);
  auto variant = [](const sim::PeopleBenchVariant& v) {
    return nlohmann::json{{"rays_per_s", v.rays_per_s}, {"rays_per_cpu_s", v.rays_per_cpu_s}};
  };
  nlohmann::json j = {{"world", file.string()},
                      {"people", r.people},
                      {"fans", r.fans},
                      {"beams_per_fan", 181},
                      {"passes", r.passes},
                      {"static_only", variant(r.static_only)},
                      {"no_people", variant(r.no_people)},
                      {"with_people", variant(r.with_people)},
                      {"no_people_over_static_cpu", r.no_people.rays_per_cpu_s / r.static_only.rays_per_cpu_s},
                      {"with_people_over_static_cpu", r.with_people.rays_per_cpu_s / r.static_only.rays_per_cpu_s},
                      {"person_hits", r.person_hits},
                      {"changed_beams", r.changed_beams}};
  AddMachineLoadJson(j, r.load);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("bench people: %s, %d people, %d fans x 181 beams (30 m), %d passes per variant\n",
              file.string().c_str(), r.people, r.fans, r.passes);
  std::printf("  static caster alone:         %.2f M rays/s wall, %.2f M rays per CPU s\n",
              r.static_only.rays_per_s / 1e6, r.static_only.rays_per_cpu_s / 1e6);
  std::printf("  people-aware, no people:     %.2f M rays/s wall, %.2f M rays per CPU s (x %.3f of static, CPU)\n",
              r.no_people.rays_per_s / 1e6, r.no_people.rays_per_cpu_s / 1e6,
              r.no_people.rays_per_cpu_s / r.static_only.rays_per_cpu_s);
  std::printf("  with the people:             %.2f M rays/s wall, %.2f M rays per CPU s (x %.3f of static, CPU)\n",
              r.with_people.rays_per_s / 1e6, r.with_people.rays_per_cpu_s / 1e6,
              r.with_people.rays_per_cpu_s / r.static_only.rays_per_cpu_s);
  std::printf("  beams ending on a person: %ld of %d; beams the people shortened: %ld\n", r.person_hits,
              r.fans * 181, r.changed_beams);
  std::printf("%s\n", MachineLoadLine(r.load).c_str());
}

}  // namespace

void RegisterPeopleCommands(CLI::App& /*app*/, CLI::App& bench, CliContext& /*ctx*/) {
  auto o = std::make_shared<PeopleBenchOptions>();
  CLI::App* b = bench.add_subcommand("people", "Laser ray casting with walking people against the static caster");
  b->add_option("--world", o->world, "World with people: name or file (default campus_people)");
  b->add_option("--fans", o->fans, "181-beam fans per pass (default 400)");
  b->add_option("--seconds", o->seconds, "Minimum time per variant (default 1)");
  b->add_flag("--json", o->json, "Machine-readable output");
  b->callback([o] { BenchPeople(*o); });
}

}  // namespace simloc::cli
