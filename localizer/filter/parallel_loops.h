// Deterministic parallel loops for the particle filter's per-particle work. Every iteration writes only its own
// outputs, so the result is the same for every thread count and equal to the serial loop's; a reduction whose
// rounding depends on the order (a sum of doubles) is left to the caller, who sums the per-particle values
// serially in index order, so the filter's numbers stay bit-identical to a fully serial filter. Small loops
// (below kParallelMinIterations) run serially: forking the threads would cost more than it saves.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace simloc {

inline constexpr std::size_t kParallelMinIterations = 8192;

// Threads for a loop of n iterations: 1 when n < min_iterations or OpenMP offers one thread, else `threads`
// (0 or negative: OpenMP's default, omp_get_max_threads()).
int LoopThreads(std::size_t n, int threads, std::size_t min_iterations = kParallelMinIterations);

// f(i) for i in [0, n), split into equal contiguous blocks (static schedule) over LoopThreads(n, threads,
// min_iterations); a loop of few but long iterations passes a small min_iterations.
template <typename F>
void ParallelFor(std::size_t n, int threads, F&& f, std::size_t min_iterations = kParallelMinIterations) {
  const int t = LoopThreads(n, threads, min_iterations);
  if (t <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) num_threads(t)
  for (std::ptrdiff_t i = 0; i < count; ++i) f(static_cast<std::size_t>(i));
}

// max over i in [0, n) of f(i), starting from `init`, as the serial loop m = std::max(m, f(i)) gives it (NaNs
// are passed over): each thread takes the max of its block, the blocks are combined in order; max is exact, so
// the value is the serial one whatever the split.
template <typename F>
double ParallelMax(std::size_t n, int threads, double init, F&& f) {
  const int t = LoopThreads(n, threads);
  if (t <= 1) {
    double m = init;
    for (std::size_t i = 0; i < n; ++i) m = std::max(m, f(i));
    return m;
  }
  std::vector<double> block_max(static_cast<std::size_t>(t), init);
#pragma omp parallel num_threads(t)
  {
    const auto b = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t first = n * b / nt, last = n * (b + 1) / nt;
    double m = init;
    for (std::size_t i = first; i < last; ++i) m = std::max(m, f(i));
    block_max[b] = m;
  }
  double m = init;
  for (double v : block_max) m = std::max(m, v);
  return m;
}

}  // namespace simloc
