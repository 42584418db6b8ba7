// The runs of a sweep: every (configuration, seed) in a fixed order (configurations in file order, seeds in
// file order within each), and the deterministic split into shards for cluster job arrays: run k of the full
// list belongs to shard k mod N, so shards are balanced across configurations.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/sweep/sweep_file.h"

namespace simloc::sim {

struct Shard {
  int index = 0;  // 0-based, as SLURM_ARRAY_TASK_ID with --array=0-(N-1)
  int count = 1;
  bool whole() const { return count == 1; }
};
// "I/N" with 0 <= I < N; throws InputError naming --shard.
Shard ParseShard(const std::string& text);

struct PlannedRun {
  std::size_t index = 0;          // position in the full list
  std::size_t configuration = 0;  // into SweepSpec::configurations
  uint64_t seed = 0;
  std::string key;  // "c000_s7": folder and record name
};

std::vector<PlannedRun> PlanRuns(const SweepSpec& spec, const Shard& shard = {});

}  // namespace simloc::sim
