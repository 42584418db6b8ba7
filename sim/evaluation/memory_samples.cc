// RSS from /proc/self/statm and the second-half growth of the samples.
#include "sim/evaluation/memory_samples.h"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>

namespace simloc::sim {

std::size_t ResidentSetBytes() {
  std::ifstream in("/proc/self/statm");
  std::size_t size_pages = 0, resident_pages = 0;
  if (!(in >> size_pages >> resident_pages)) return 0;
  const long page = sysconf(_SC_PAGESIZE);
  return resident_pages * static_cast<std::size_t>(page > 0 ? page : 4096);
}

namespace {

// Index of the mid-run sample; samples.size() when there is none to compare.
std::size_t MidIndex(const std::vector<MemorySample>& s) {
  if (s.size() < 2 || s.back().rss_bytes == 0) return s.size();
  const double half_s = 0.5 * s.back().stamp_s;
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    if (s[i].stamp_s >= half_s) return i;
  return s.size() - 2;
}

double Mb(double bytes) { return bytes / 1e6; }

}  // namespace

double MemorySamples::RssGrowthSecondHalfMb() const {
  const std::size_t mid = MidIndex(samples_);
  if (mid >= samples_.size()) return std::numeric_limits<double>::quiet_NaN();
  return Mb(static_cast<double>(samples_.back().rss_bytes) - static_cast<double>(samples_[mid].rss_bytes));
}

double MemorySamples::UnexplainedGrowthSecondHalfMb() const {
  const std::size_t mid = MidIndex(samples_);
  if (mid >= samples_.size()) return std::numeric_limits<double>::quiet_NaN();
  const double recorded =
      static_cast<double>(samples_.back().recorded_bytes) - static_cast<double>(samples_[mid].recorded_bytes);
  return RssGrowthSecondHalfMb() - Mb(recorded);
}

}  // namespace simloc::sim
