// Thread counts of the filter's deterministic parallel loops (see parallel_loops.h).
#include "localizer/filter/parallel_loops.h"

#include <omp.h>

namespace simloc {

int LoopThreads(std::size_t n, int threads, std::size_t min_iterations) {
  if (n < 2 || n < min_iterations) return 1;
  const int t = threads > 0 ? threads : omp_get_max_threads();
  return t > 1 ? t : 1;
}

}  // namespace simloc
