// Map grid geometry and the shared ray traversal of the grid maps (MLS, elevation): an exact 2-D DDA over the
// cells the ray's ground projection crosses, optionally hierarchical over a z-range pyramid so that rays skip
// blocks whose occupied height range they cannot touch. The level-0 cell test always receives the cell's own
// [t_enter, t_exit] computed from its index alone, so the plain and the pyramid traversal hand identical
// arguments to it and therefore return identical ranges.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace simloc {

// A regular grid of square cells. Cell (i, j) covers x in [origin_x_m + i * cell_m, origin_x_m + (i+1) * cell_m)
// and likewise in y; cells are stored row-major, index j * cols + i.
struct MapGrid {
  double cell_m = 0.1;
  double origin_x_m = 0.0;  // corner of cell (0, 0), world frame
  double origin_y_m = 0.0;
  int cols = 0;  // along x
  int rows = 0;  // along y

  std::size_t NumCells() const { return static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows); }
  double max_x_m() const { return origin_x_m + cols * cell_m; }
  double max_y_m() const { return origin_y_m + rows * cell_m; }
  // Cell containing (x, y), or nullopt outside the grid.
  std::optional<std::pair<int, int>> CellOf(double x_m, double y_m) const {
    const double fi = std::floor((x_m - origin_x_m) / cell_m), fj = std::floor((y_m - origin_y_m) / cell_m);
    if (!(fi >= 0 && fj >= 0 && fi < cols && fj < rows)) return std::nullopt;
    return std::pair<int, int>{static_cast<int>(fi), static_cast<int>(fj)};
  }
  std::size_t Index(int i, int j) const { return static_cast<std::size_t>(j) * cols + i; }
};

namespace internal {

// Per-block occupied height range [min_bottom, max_top] at levels 1..n (level l blocks cover factor^l cells per
// axis). Empty blocks hold min_bottom = +inf, max_top = -inf, so every ray skips them.
struct ZRangePyramid {
  // One block's occupied range and its free band (a height band free in every cell of the block; empty when
  // band_lo_m >= band_hi_m): a ray between the ground and an overhang (under a canopy or a deck) skips the block
  // although it is inside its height range. Packed, so a block costs one cache line fetch.
  struct Block {
    float min_bottom_m, max_top_m, band_lo_m, band_hi_m;
  };
  // Blocks are stored in 4 x 4 tiles, so that a ray's neighbouring blocks in any direction share cache lines.
  struct Level {
    int cols = 0, rows = 0;
    std::size_t tiles_x = 0;
    double block_m = 0.0;
    std::vector<Block> blocks;
    std::size_t Index(int i, int j) const {
      return ((static_cast<std::size_t>(j >> 2) * tiles_x + static_cast<std::size_t>(i >> 2)) << 4) +
             static_cast<std::size_t>(((j & 3) << 2) | (i & 3));
    }
  };
  int factor = 4;
  std::vector<Level> levels;  // levels[0] is level 1
  float global_min_bottom_m = std::numeric_limits<float>::infinity();
  float global_max_top_m = -std::numeric_limits<float>::infinity();

  std::size_t MemoryBytes() const {
    std::size_t bytes = 0;
    for (const Level& level : levels) bytes += level.blocks.size() * sizeof(Block);
    return bytes;
  }
};

// Builds the pyramid from per-cell ranges (grid order); num_levels == 0 gives only the global range. band_lo_m and
// band_hi_m (optional, empty or one per cell) give each cell's free band; blocks keep the intersection.
ZRangePyramid BuildZRangePyramid(const MapGrid& grid, const std::vector<float>& min_bottom_m,
                                 const std::vector<float>& max_top_m, int factor, int num_levels,
                                 const std::vector<float>& band_lo_m = {}, const std::vector<float>& band_hi_m = {});

// A ray prepared for traversal, clipped to the grid box and to the map's height range.
struct GridRay {
  double ox, oy, oz, dx, dy, dz;
  double inv_dx, inv_dy;
  int step_x, step_y;
  double t_lo, t_hi;  // clipped parameter range, t_lo <= t_hi when valid
};

// Slack added to block height ranges before skipping them: far above double rounding of z along a ray, far
// below any map feature, so a skipped block can never contain a cell the plain walk would have hit.
inline constexpr double kSkipSlackM = 1e-4;

// Returns nullopt when the ray misses the grid box or the height slab [z_lo, z_hi] within max_range.
inline std::optional<GridRay> PrepareRay(const MapGrid& grid, double ox, double oy, double oz, double dx, double dy,
                                         double dz, double max_range_m, double z_lo, double z_hi) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  GridRay r{ox, oy, oz, dx, dy, dz, 0, 0, 0, 0, 0.0, max_range_m};
  if (!(max_range_m > 0)) return std::nullopt;
  // A NaN would make the walk step nowhere forever.
  if (!std::isfinite(ox) || !std::isfinite(oy) || !std::isfinite(oz) || !std::isfinite(dx) || !std::isfinite(dy) ||
      !std::isfinite(dz) || std::isnan(max_range_m))
    return std::nullopt;
  auto slab = [&](double o, double d, double lo, double hi, double& inv, int& step) {
    if (d == 0.0) {
      inv = kInf;
      step = 0;
      return o >= lo && o < hi;
    }
    inv = 1.0 / d;
    step = d > 0 ? 1 : -1;
    double t0 = (lo - o) * inv, t1 = (hi - o) * inv;
    if (t0 > t1) std::swap(t0, t1);
    r.t_lo = std::max(r.t_lo, t0);
    r.t_hi = std::min(r.t_hi, t1);
    return true;
  };
  if (!slab(ox, dx, grid.origin_x_m, grid.max_x_m(), r.inv_dx, r.step_x)) return std::nullopt;
  if (!slab(oy, dy, grid.origin_y_m, grid.max_y_m(), r.inv_dy, r.step_y)) return std::nullopt;
  if (dz == 0.0) {
    if (oz < z_lo || oz > z_hi) return std::nullopt;
  } else {
    double t0 = (z_lo - oz) / dz, t1 = (z_hi - oz) / dz;
    if (t0 > t1) std::swap(t0, t1);
    if (std::isfinite(t0) || t0 > 0) r.t_lo = std::max(r.t_lo, t0);
    if (std::isfinite(t1) || t1 < 0) r.t_hi = std::min(r.t_hi, t1);
  }
  if (!(r.t_lo <= r.t_hi)) return std::nullopt;
  return r;
}

// Walks the cells of one level between parameters [ta, tb], restricted to the index box [i_lo, i_hi] x
// [j_lo, j_hi] of that level. At level 0 it calls cell_hit(i, j, t0, t1, origin_in_cell) with the cell's own
// clipped interval and returns the first range the test reports (>= 0); at higher levels it descends into the
// blocks whose height range the ray segment can touch. Returns a negative value when nothing is hit.
// floor(v) clamped to [lo, hi], without a libm call (baseline x86-64 has no rounding instruction).
inline int ClampedFloor(double v, int lo, int hi) {
  if (!(v > lo)) return lo;  // also NaN
  if (v >= hi) return hi;
  const int k = static_cast<int>(v);  // truncation == floor for v > lo >= 0
  return k;
}

#ifdef SIMLOC_MAP_STATS
inline thread_local long g_walk_steps[8] = {0, 0, 0, 0, 0, 0, 0, 0};
#endif

template <typename CellHit>
double WalkLevel(const MapGrid& grid, const ZRangePyramid* pyramid, const GridRay& r, int level, int i_lo, int i_hi,
                 int j_lo, int j_hi, double ta, double tb, const CellHit& cell_hit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const ZRangePyramid::Level* blocks = level > 0 ? &pyramid->levels[level - 1] : nullptr;
  const double s = level > 0 ? blocks->block_m : grid.cell_m;
  const double x_start = r.ox + r.dx * ta, y_start = r.oy + r.dy * ta;
  int i = ClampedFloor((x_start - grid.origin_x_m) / s, i_lo, i_hi);
  int j = ClampedFloor((y_start - grid.origin_y_m) / s, j_lo, j_hi);
  double t_cur = ta;
  for (;;) {
    const double tx = r.step_x > 0   ? (grid.origin_x_m + (i + 1) * s - r.ox) * r.inv_dx
                      : r.step_x < 0 ? (grid.origin_x_m + i * s - r.ox) * r.inv_dx
                                     : kInf;
    const double ty = r.step_y > 0   ? (grid.origin_y_m + (j + 1) * s - r.oy) * r.inv_dy
                      : r.step_y < 0 ? (grid.origin_y_m + j * s - r.oy) * r.inv_dy
                                     : kInf;
    const double t_exit = std::min(tx, ty);
#ifdef SIMLOC_MAP_STATS
    ++g_walk_steps[level];
#endif
    if (level == 0) {
      const double ex = r.step_x > 0   ? (grid.origin_x_m + i * s - r.ox) * r.inv_dx
                        : r.step_x < 0 ? (grid.origin_x_m + (i + 1) * s - r.ox) * r.inv_dx
                                       : -kInf;
      const double ey = r.step_y > 0   ? (grid.origin_y_m + j * s - r.oy) * r.inv_dy
                        : r.step_y < 0 ? (grid.origin_y_m + (j + 1) * s - r.oy) * r.inv_dy
                                       : -kInf;
      const double t_enter_raw = std::max(ex, ey);
      const double t0 = std::max(t_enter_raw, r.t_lo), t1 = std::min(t_exit, r.t_hi);
      if (t0 <= t1) {
        const double t = cell_hit(i, j, t0, t1, t_enter_raw <= 0.0 && t_exit >= 0.0);
        if (t >= 0.0) return t;
      }
    } else {
      const double t_end = std::min(t_exit, tb);
      const ZRangePyramid::Block& block = blocks->blocks[blocks->Index(i, j)];
      const double za = r.oz + r.dz * t_cur, zb = r.oz + r.dz * t_end;
      const double z_lo = std::min(za, zb), z_hi = std::max(za, zb);
      const bool touches = z_hi >= block.min_bottom_m - kSkipSlackM && z_lo <= block.max_top_m + kSkipSlackM &&
                           !(z_lo > block.band_lo_m + kSkipSlackM && z_hi < block.band_hi_m - kSkipSlackM);
      if (touches) {
        const int f = pyramid->factor;
        const int child_cols = level > 1 ? pyramid->levels[level - 2].cols : grid.cols;
        const int child_rows = level > 1 ? pyramid->levels[level - 2].rows : grid.rows;
        const double t = WalkLevel(grid, pyramid, r, level - 1, i * f, std::min(i * f + f - 1, child_cols - 1), j * f,
                                   std::min(j * f + f - 1, child_rows - 1), t_cur, t_end, cell_hit);
        if (t >= 0.0) return t;
      }
    }
    if (t_exit >= tb) return -1.0;
    t_cur = t_exit;
    if (tx <= ty) {
      i += r.step_x;
      if (i < i_lo || i > i_hi) return -1.0;
    } else {
      j += r.step_y;
      if (j < j_lo || j > j_hi) return -1.0;
    }
  }
}

// Casts through the whole grid, from the top pyramid level (use_pyramid) or cell by cell.
template <typename CellHit>
double WalkGrid(const MapGrid& grid, const ZRangePyramid& pyramid, const GridRay& r, bool use_pyramid,
                const CellHit& cell_hit) {
  const int level = use_pyramid ? static_cast<int>(pyramid.levels.size()) : 0;
  const int cols = level > 0 ? pyramid.levels[level - 1].cols : grid.cols;
  const int rows = level > 0 ? pyramid.levels[level - 1].rows : grid.rows;
  return WalkLevel(grid, &pyramid, r, level, 0, cols - 1, 0, rows - 1, r.t_lo, r.t_hi, cell_hit);
}

}  // namespace internal
}  // namespace simloc
