// Building the z-range pyramid that lets grid-map rays skip empty space (see map_grid.h).
#include "localizer/internal/map_grid.h"

namespace simloc::internal {

ZRangePyramid BuildZRangePyramid(const MapGrid& grid, const std::vector<float>& min_bottom_m,
                                 const std::vector<float>& max_top_m, int factor, int num_levels) {
  ZRangePyramid pyramid;
  pyramid.factor = std::max(2, factor);
  for (std::size_t c = 0; c < min_bottom_m.size(); ++c) {
    pyramid.global_min_bottom_m = std::min(pyramid.global_min_bottom_m, min_bottom_m[c]);
    pyramid.global_max_top_m = std::max(pyramid.global_max_top_m, max_top_m[c]);
  }
  const std::vector<float>* child_lo = &min_bottom_m;
  const std::vector<float>* child_hi = &max_top_m;
  int child_cols = grid.cols, child_rows = grid.rows;
  double block_m = grid.cell_m;
  for (int l = 0; l < num_levels; ++l) {
    // A level of a single block would test nothing the global range does not.
    if (child_cols <= 1 && child_rows <= 1) break;
    ZRangePyramid::Level level;
    const int f = pyramid.factor;
    level.cols = (child_cols + f - 1) / f;
    level.rows = (child_rows + f - 1) / f;
    block_m *= f;
    level.block_m = block_m;
    level.min_bottom_m.assign(static_cast<std::size_t>(level.cols) * level.rows, std::numeric_limits<float>::infinity());
    level.max_top_m.assign(level.min_bottom_m.size(), -std::numeric_limits<float>::infinity());
    for (int cj = 0; cj < child_rows; ++cj) {
      for (int ci = 0; ci < child_cols; ++ci) {
        const std::size_t c = static_cast<std::size_t>(cj) * child_cols + ci;
        const std::size_t b = static_cast<std::size_t>(cj / f) * level.cols + ci / f;
        level.min_bottom_m[b] = std::min(level.min_bottom_m[b], (*child_lo)[c]);
        level.max_top_m[b] = std::max(level.max_top_m[b], (*child_hi)[c]);
      }
    }
    pyramid.levels.push_back(std::move(level));
    child_lo = &pyramid.levels.back().min_bottom_m;
    child_hi = &pyramid.levels.back().max_top_m;
    child_cols = pyramid.levels.back().cols;
    child_rows = pyramid.levels.back().rows;
  }
  return pyramid;
}

}  // namespace simloc::internal
