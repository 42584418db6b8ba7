// Laser ray casting with walking people: the cost of the moving people (sim/world/walking_people.h) beside the
// static grid, measured in one process run so machine load cancels in the ratios. The same 181-beam fans are
// cast three ways, interleaved pass by pass: the static caster alone (the path every world without people
// takes), the people-aware overload with no people (its dispatch), and with the people of the fan's time
// (DynamicShapes built per fan, as the laser does per scan). Fans look at a person from a few metres behind
// it, so the people are really in the beams. For `simloc bench people`; figures are measured, never asserted.
#pragma once

#include "sim/bench/machine_load.h"
#include "sim/world/world_description.h"

namespace simloc::sim {

struct PeopleBenchParams {
  int fans = 400;            // > 0
  double min_seconds = 1.0;  // per variant, > 0
  void ValidateOrThrow() const;
};

struct PeopleBenchVariant {
  double rays_per_s = 0.0;      // wall clock
  double rays_per_cpu_s = 0.0;  // per thread CPU second
};

struct PeopleBenchResult {
  int people = 0;
  int fans = 0;
  int passes = 0;  // per variant
  PeopleBenchVariant static_only, no_people, with_people;
  long person_hits = 0;   // beams of one pass that ended on a person
  long changed_beams = 0;  // beams whose range the people changed (shortened)
  MachineLoad load;
};

// Throws InputError when the world has no people.
PeopleBenchResult RunPeopleBench(const WorldDescription& world, const PeopleBenchParams& params);

}  // namespace simloc::sim
