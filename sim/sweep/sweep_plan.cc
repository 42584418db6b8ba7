#include "sim/sweep/sweep_plan.h"

#include "localizer/common/input_error.h"

namespace simloc::sim {

Shard ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto bad = [&] { throw InputError("--shard", 0, text, "expected I/N with 0 <= I < N (e.g. 0/4)"); };
  if (slash == std::string::npos) bad();
  const std::string i = text.substr(0, slash), n = text.substr(slash + 1);
  for (const std::string* s : {&i, &n}) {
    if (s->empty() || s->size() > 6 || s->find_first_not_of("0123456789") != std::string::npos) bad();
  }
  Shard shard{std::stoi(i), std::stoi(n)};
  if (shard.count < 1 || shard.index >= shard.count) bad();
  return shard;
}

std::vector<PlannedRun> PlanRuns(const SweepSpec& spec, const Shard& shard) {
  std::vector<PlannedRun> runs;
  std::size_t k = 0;
  for (std::size_t c = 0; c < spec.configurations.size(); ++c) {
    for (uint64_t seed : spec.seeds) {
      if (static_cast<int>(k % shard.count) == shard.index) {
        runs.push_back({k, c, seed, spec.configurations[c].id + "_s" + std::to_string(seed)});
      }
      ++k;
    }
  }
  return runs;
}

}  // namespace simloc::sim
