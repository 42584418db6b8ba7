// Building the z-range pyramid that lets grid-map rays skip empty space (see map_grid.h).
#include "localizer/map/internal/map_grid.h"

namespace simloc::internal {

ZRangePyramid BuildZRangePyramid(const MapGrid& grid, const std::vector<float>& min_bottom_m,
                                 const std::vector<float>& max_top_m, int factor, int num_levels,
                                 const std::vector<float>& band_lo_m, const std::vector<float>& band_hi_m) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const bool bands = band_lo_m.size() == min_bottom_m.size() && band_hi_m.size() == min_bottom_m.size();
  ZRangePyramid pyramid;
  pyramid.factor = std::max(2, factor);
  std::vector<ZRangePyramid::Block> cells(min_bottom_m.size());
  for (std::size_t c = 0; c < min_bottom_m.size(); ++c) {
    pyramid.global_min_bottom_m = std::min(pyramid.global_min_bottom_m, min_bottom_m[c]);
    pyramid.global_max_top_m = std::max(pyramid.global_max_top_m, max_top_m[c]);
    // Without bands, an empty band (+inf, -inf) never lets a ray skip.
    cells[c] = {min_bottom_m[c], max_top_m[c], bands ? band_lo_m[c] : kInf, bands ? band_hi_m[c] : -kInf};
  }
  const std::vector<ZRangePyramid::Block>* child = &cells;
  const ZRangePyramid::Level* child_level = nullptr;  // null: the row-major cells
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
    level.inv_block_m = 1.0 / block_m;
    level.tiles_x = static_cast<std::size_t>((level.cols + 3) / 4);
    level.blocks.assign(level.tiles_x * static_cast<std::size_t>((level.rows + 3) / 4) * 16, {kInf, -kInf, -kInf, kInf});
    for (int cj = 0; cj < child_rows; ++cj) {
      for (int ci = 0; ci < child_cols; ++ci) {
        const ZRangePyramid::Block& c =
            (*child)[child_level ? child_level->Index(ci, cj) : static_cast<std::size_t>(cj) * child_cols + ci];
        ZRangePyramid::Block& b = level.blocks[level.Index(ci / f, cj / f)];
        b.min_bottom_m = std::min(b.min_bottom_m, c.min_bottom_m);
        b.max_top_m = std::max(b.max_top_m, c.max_top_m);
        b.band_lo_m = std::max(b.band_lo_m, c.band_lo_m);
        b.band_hi_m = std::min(b.band_hi_m, c.band_hi_m);
      }
    }
    pyramid.levels.push_back(std::move(level));
    child = &pyramid.levels.back().blocks;
    child_level = &pyramid.levels.back();
    child_cols = pyramid.levels.back().cols;
    child_rows = pyramid.levels.back().rows;
  }
  // Widen every block by the skip slack once here instead of per step; rounding away from the block keeps the
  // skip test at least as conservative as the exact double bound.
  auto widen = [](float v, double delta) {
    const double target = double(v) + delta;
    float f = static_cast<float>(target);
    if (delta < 0 && double(f) > target) f = std::nextafter(f, -kInf);
    if (delta > 0 && double(f) < target) f = std::nextafter(f, kInf);
    return f;
  };
  for (ZRangePyramid::Level& level : pyramid.levels)
    for (ZRangePyramid::Block& b : level.blocks)
      b = {widen(b.min_bottom_m, -kSkipSlackM), widen(b.max_top_m, kSkipSlackM), widen(b.band_lo_m, kSkipSlackM),
           widen(b.band_hi_m, -kSkipSlackM)};
  return pyramid;
}

}  // namespace simloc::internal
