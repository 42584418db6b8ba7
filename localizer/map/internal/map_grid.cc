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
  const ZRangePyramid::Block* child = cells.data();
  const ZRangePyramid::Level* child_level = nullptr;  // null: the row-major cells
  int child_cols = grid.cols, child_rows = grid.rows;
  double block_m = grid.cell_m;
  for (int l = 0; l < num_levels; ++l) {
    // A level of a single block would test nothing the global range does not.
    if (child_cols <= 1 && child_rows <= 1) break;
    ZRangePyramid::Level level;
    const int f = pyramid.factor;
    level.child_cols = child_cols;
    level.child_rows = child_rows;
    level.cols = (child_cols + f - 1) / f;
    level.rows = (child_rows + f - 1) / f;
    block_m *= f;
    level.block_m = block_m;
    level.inv_block_m = 1.0 / block_m;
    level.blocks.assign(static_cast<std::size_t>(level.cols) * static_cast<std::size_t>(level.rows), {kInf, -kInf, -kInf, kInf});
    for (int cj = 0; cj < child_rows; ++cj) {
      for (int ci = 0; ci < child_cols; ++ci) {
        const ZRangePyramid::Block& c =
            child[child_level ? child_level->Index(ci, cj) : static_cast<std::size_t>(cj) * child_cols + ci];
        ZRangePyramid::Block& b = level.blocks[level.Index(ci / f, cj / f)];
        b.min_bottom_m = std::min(b.min_bottom_m, c.min_bottom_m);
        b.max_top_m = std::max(b.max_top_m, c.max_top_m);
        b.band_lo_m = std::max(b.band_lo_m, c.band_lo_m);
        b.band_hi_m = std::min(b.band_hi_m, c.band_hi_m);
      }
    }
    pyramid.levels.push_back(std::move(level));
    child = pyramid.levels.back().blocks.data();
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

namespace simloc::internal {

ClearanceGrid BuildClearanceGrid(const MapGrid& grid, const std::vector<uint32_t>& offsets,
                                 const std::vector<float>& bottom_m, const std::vector<float>& top_m,
                                 int block_cells, double slab_m, double z_lo_m, double z_hi_m, int max_slabs) {
  ClearanceGrid cg;
  if (!(z_hi_m >= z_lo_m) || !std::isfinite(z_lo_m) || !std::isfinite(z_hi_m) || grid.NumCells() == 0 ||
      !(slab_m > 0.0) || max_slabs < 1)
    return cg;
  block_cells = std::max(1, block_cells);
  const double pad = 2.0 * kSkipSlackM;
  z_lo_m -= 2.0 * pad;
  z_hi_m += 2.0 * pad;
  int slabs = static_cast<int>(std::ceil((z_hi_m - z_lo_m) / slab_m));
  if (slabs > max_slabs) {
    slab_m = (z_hi_m - z_lo_m) / max_slabs;
    slabs = max_slabs;
  }
  slabs = std::max(1, slabs);
  cg.cols = (grid.cols + block_cells - 1) / block_cells;
  cg.rows = (grid.rows + block_cells - 1) / block_cells;
  cg.slabs = slabs;
  cg.block_m = grid.cell_m * block_cells;
  cg.inv_block_m = 1.0 / cg.block_m;
  cg.slab_m = slab_m;
  cg.inv_slab_m = 1.0 / slab_m;
  cg.z_base_m = z_lo_m;
  const std::size_t plane = static_cast<std::size_t>(cg.cols) * cg.rows;
  constexpr uint8_t kFar = 255;
  cg.clearance.assign(plane * slabs, kFar);
  // Occupied voxels: every slab a padded interval reaches into (rounded outwards).
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.cols; ++i) {
      const std::size_t c = grid.Index(i, j);
      const std::size_t v = static_cast<std::size_t>(j / block_cells) * cg.cols + static_cast<std::size_t>(i / block_cells);
      for (uint32_t p = offsets[c]; p < offsets[c + 1]; ++p) {
        const int k0 = std::clamp(static_cast<int>(std::floor((bottom_m[p] - pad - z_lo_m) * cg.inv_slab_m)), 0, slabs - 1);
        const int k1 = std::clamp(static_cast<int>(std::floor((top_m[p] + pad - z_lo_m) * cg.inv_slab_m)), 0, slabs - 1);
        for (int k = k0; k <= k1; ++k) cg.clearance[k * plane + v] = 0;
      }
    }
  // Chessboard distance transform per slab (two raster passes over the 8-neighbourhood are exact for it).
  const int cols = cg.cols, rows = cg.rows;
  for (int k = 0; k < slabs; ++k) {
    uint8_t* d = cg.clearance.data() + k * plane;
    auto relax = [&](int i, int j, int ni, int nj) {
      if (ni < 0 || nj < 0 || ni >= cols || nj >= rows) return;
      const int n = d[static_cast<std::size_t>(nj) * cols + ni];
      uint8_t& here = d[static_cast<std::size_t>(j) * cols + i];
      if (n + 1 < here) here = static_cast<uint8_t>(n + 1);
    };
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < cols; ++i) {
        relax(i, j, i - 1, j);
        relax(i, j, i - 1, j - 1);
        relax(i, j, i, j - 1);
        relax(i, j, i + 1, j - 1);
      }
    for (int j = rows - 1; j >= 0; --j)
      for (int i = cols - 1; i >= 0; --i) {
        relax(i, j, i + 1, j);
        relax(i, j, i + 1, j + 1);
        relax(i, j, i, j + 1);
        relax(i, j, i - 1, j + 1);
      }
  }
  return cg;
}

}  // namespace simloc::internal
