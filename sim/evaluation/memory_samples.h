// MemorySamples: the process's resident set size sampled over a run's simulated time, for the soak test
// (issue 14 item 6, docs/reliability.md). A run legitimately grows by what it records for its metrics (the
// trajectories, statuses, diagnostics and particle snapshots held until the end), so each sample also holds
// those bytes, and the figure that must stay flat is the growth that the recording does not explain:
//   unexplained growth = (RSS at the end - RSS at mid-run) - (recorded bytes at the end - at mid-run),
// with mid-run the first sample at or after half the run's last sample time. Linux only (/proc/self/statm);
// elsewhere RSS reads 0 and the growth is not measured.
#pragma once

#include <cstddef>
#include <vector>

namespace simloc::sim {

// Resident set size of this process [bytes]; 0 when it cannot be read.
std::size_t ResidentSetBytes();

struct MemorySample {
  double stamp_s = 0.0;       // simulated time
  std::size_t rss_bytes = 0;
  std::size_t recorded_bytes = 0;
};

class MemorySamples {
 public:
  explicit MemorySamples(double period_s = 60.0) : period_s_(period_s) {}
  // True when a sample is due at `stamp_s` (the first call, then every period_s of simulated time).
  bool Due(double stamp_s) const { return samples_.empty() || stamp_s >= samples_.back().stamp_s + period_s_; }
  void Add(const MemorySample& sample) { samples_.push_back(sample); }
  const std::vector<MemorySample>& samples() const { return samples_; }
  // The unexplained growth of the second half [MB = 1e6 bytes]; NaN with fewer than 2 samples or no RSS.
  double UnexplainedGrowthSecondHalfMb() const;
  // Plain RSS growth over the second half [MB]; NaN as above.
  double RssGrowthSecondHalfMb() const;

 private:
  double period_s_;
  std::vector<MemorySample> samples_;
};

}  // namespace simloc::sim
