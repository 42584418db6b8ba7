// Map grid geometry and the shared ray traversal of the grid maps (MLS, elevation): an exact 2-D DDA over the
// cells the ray's ground projection crosses, optionally hierarchical over a z-range pyramid so that rays skip
// blocks whose occupied height range they cannot touch. The level-0 cell test always receives the cell's own
// [t_enter, t_exit] computed from its index alone, so the plain and the pyramid traversal hand identical
// arguments to it and therefore return identical ranges.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "localizer/map/internal/huge_page_allocator.h"
#include "localizer/map/map.h"

namespace simloc {

// The documented ranges of map values (docs/formats.md, "Map files"). Map files and map constructors reject
// anything outside them: a cell of 5e-324 m or an origin at 1e300 m is finite and passes a checksum, but every
// cell lookup after it overflows.
inline constexpr double kMinMapCellM = 1e-3;
inline constexpr double kMaxMapCellM = 100.0;
inline constexpr double kMaxMapAbsCoordinateM = 1e7;  // |x|, |y| of the origin and of the far corner
inline constexpr double kMaxMapAbsHeightM = 1e5;      // |z| of a surface, and a patch's depth
inline constexpr double kMaxMapVarianceM2 = 1e4;      // an MLS patch's height variance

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

// Why `grid` is outside the documented ranges (as {key, reason}), or nullopt when it is fine.
inline std::optional<std::pair<std::string, std::string>> GridRangeError(const MapGrid& grid) {
  if (!(grid.cell_m >= kMinMapCellM && grid.cell_m <= kMaxMapCellM))
    return std::pair<std::string, std::string>{"cell_m", "cell size " + std::to_string(grid.cell_m) + " m must be > 0 and in [" +
                                                             std::to_string(kMinMapCellM) + ", " +
                                                             std::to_string(kMaxMapCellM) + "] m"};
  const auto inside = [](double v) { return std::abs(v) <= kMaxMapAbsCoordinateM; };
  if (!inside(grid.origin_x_m) || !inside(grid.origin_y_m) || !inside(grid.max_x_m()) || !inside(grid.max_y_m()))
    return std::pair<std::string, std::string>{"origin", "the grid [" + std::to_string(grid.origin_x_m) + ", " +
                                                             std::to_string(grid.max_x_m()) + "] x [" +
                                                             std::to_string(grid.origin_y_m) + ", " +
                                                             std::to_string(grid.max_y_m()) +
                                                             "] m is not finite or reaches beyond +-1e7 m"};
  return std::nullopt;
}

namespace internal {

// Per-block occupied height range [min_bottom, max_top] at levels 1..n (level l blocks cover factor^l cells per
// axis). Empty blocks hold min_bottom = +inf, max_top = -inf, so every ray skips them.
struct ZRangePyramid {
  // One block's occupied range and its free band (a height band free in every cell of the block; empty when
  // band_lo_m >= band_hi_m): a ray between the ground and an overhang (under a canopy or a deck) skips the block
  // although it is inside its height range. Packed, so a block costs one cache line fetch. The stored bounds
  // already include kSkipSlackM, rounded outwards to float, so the walk compares the ray's heights directly.
  // Held as doubles (the same float values): the test then needs no float-to-double conversion per step
  // (-3.5 % instructions per ray on the campus map, docs/benchmarks.md), at 32 bytes per block.
  struct Block {
    double min_bottom_m, max_top_m, band_lo_m, band_hi_m;
  };
  // Blocks are stored row-major, so that a step of the walk moves the block index by +-1 or +-cols instead of
  // recomputing it (4 x 4 tiles measured slower: the index cost more than the cache lines saved).
  struct Level {
    int cols = 0, rows = 0;
    int child_cols = 0, child_rows = 0;  // of the level below (the grid's cells under level 1)
    double block_m = 0.0;
    double inv_block_m = 0.0;  // the walk's start-block floor multiplies: a division per descent cost ~6 %
    std::vector<Block, internal::HugePageAllocator<Block>> blocks;
    std::size_t Index(int i, int j) const { return static_cast<std::size_t>(j) * static_cast<std::size_t>(cols) + i; }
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

// Empty-space skipping in large steps: the grid's cells grouped into square blocks (block_cells per side) and
// the height into slabs; per (block, slab) the Chebyshev radius, in blocks and within the same slab, of the
// empty square around it: clearance c > 0 says that every block within c - 1 blocks of it holds no occupied
// interval reaching into the slab (padded by 2 x kSkipSlackM), 0 that the block itself does. A ray inside such a
// box can jump to where it leaves the box or the slab without testing a cell (WalkGridWithClearance). Capped
// at 255.
struct ClearanceGrid {
  int cols = 0, rows = 0, slabs = 0;
  double block_m = 0.0, inv_block_m = 0.0;
  double slab_m = 0.0, inv_slab_m = 0.0;
  double z_base_m = 0.0;  // bottom of slab 0
  std::vector<uint8_t> clearance;  // index (k * rows + j) * cols + i
  bool empty() const { return clearance.empty(); }
  uint8_t At(int i, int j, int k) const {
    return clearance[(static_cast<std::size_t>(k) * static_cast<std::size_t>(rows) + static_cast<std::size_t>(j)) *
                         static_cast<std::size_t>(cols) +
                     static_cast<std::size_t>(i)];
  }
  std::size_t MemoryBytes() const { return clearance.size(); }
};

// Builds the clearance grid from the occupied intervals [bottom_m[p], top_m[p]] of each cell c (grid order),
// p in [offsets[c], offsets[c + 1]). Slabs of slab_m over [z_lo_m, z_hi_m] (thicker when that would need more
// than max_slabs). Returns an empty grid when there is nothing occupied.
ClearanceGrid BuildClearanceGrid(const MapGrid& grid, const std::vector<uint32_t>& offsets,
                                 const std::vector<float>& bottom_m, const std::vector<float>& top_m,
                                 int block_cells, double slab_m, double z_lo_m, double z_hi_m, int max_slabs = 512);

// A ray prepared for traversal, clipped to the grid box and to the map's height range.
struct GridRay {
  double ox, oy, oz, dx, dy, dz;
  double inv_dx, inv_dy;
  double inv_cell;  // 1 / grid.cell_m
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
  GridRay r{ox, oy, oz, dx, dy, dz, 0, 0, 1.0 / grid.cell_m, 0, 0, 0.0, max_range_m};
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

// floor(v) clamped to [lo, hi], without a libm call (baseline x86-64 has no rounding instruction).
// Branch-free (maxsd, minsd): the walk's start cells are unpredictable, a mispredicted branch costs more.
inline int ClampedFloor(double v, int lo, int hi) {
  const double lo_d = lo, hi_d = hi;
  v = v > lo_d ? v : lo_d;  // also NaN -> lo
  v = v < hi_d ? v : hi_d;
  return static_cast<int>(v);  // truncation == floor for v >= lo >= 0
}

#ifdef SIMLOC_MAP_STATS
inline thread_local long g_walk_steps[8] = {0, 0, 0, 0, 0, 0, 0, 0};
#endif

// Parameter where the ray crosses the grid line k (x or y) of a level with block size s. Every boundary parameter
// of the walk comes from this one expression, so a value carried from one cell to the next (the exit of a cell
// is the entry of its neighbour) is bit-identical to recomputing it from the neighbour's index.
inline double LineT(double origin_m, int k, double s, double o, double inv) { return (origin_m + k * s - o) * inv; }

// Walks the cells between parameters [ta, tb] within the index box [i_lo, i_hi] x [j_lo, j_hi], calling
// cell_hit(i, j, t0, t1, origin_in_cell) with each cell's own clipped interval; returns the first range the test
// reports (>= 0), or a negative value when nothing is hit.
template <typename CellHit>
[[gnu::always_inline]] inline double WalkCells(const MapGrid& grid, const GridRay& r, int i_lo, int i_hi, int j_lo, int j_hi, double ta, double tb,
                 const CellHit& cell_hit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double s = grid.cell_m, gx = grid.origin_x_m, gy = grid.origin_y_m;
  const double x_start = r.ox + r.dx * ta, y_start = r.oy + r.dy * ta;
  int i = ClampedFloor((x_start - gx) * r.inv_cell, i_lo, i_hi);
  int j = ClampedFloor((y_start - gy) * r.inv_cell, j_lo, j_hi);
  const int sx = r.step_x, sy = r.step_y;
  // Exit (tx, ty) and entry (ex, ey) parameters of the current column and row; a step carries the exit over as
  // the next entry and computes only the new exit.
  double tx = kInf, ex = -kInf, ty = kInf, ey = -kInf;
  if (sx > 0) tx = LineT(gx, i + 1, s, r.ox, r.inv_dx), ex = LineT(gx, i, s, r.ox, r.inv_dx);
  else if (sx < 0) tx = LineT(gx, i, s, r.ox, r.inv_dx), ex = LineT(gx, i + 1, s, r.ox, r.inv_dx);
  if (sy > 0) ty = LineT(gy, j + 1, s, r.oy, r.inv_dy), ey = LineT(gy, j, s, r.oy, r.inv_dy);
  else if (sy < 0) ty = LineT(gy, j, s, r.oy, r.inv_dy), ey = LineT(gy, j + 1, s, r.oy, r.inv_dy);
  const int x_next = sx > 0 ? 1 : 0, y_next = sy > 0 ? 1 : 0;
  for (;;) {
#ifdef SIMLOC_MAP_STATS
    ++g_walk_steps[0];
#endif
    const double t_exit = std::min(tx, ty);
    const double t_enter_raw = std::max(ex, ey);
    const double t0 = std::max(t_enter_raw, r.t_lo), t1 = std::min(t_exit, r.t_hi);
    if (t0 <= t1) {
      const double t = cell_hit(i, j, t0, t1, t_enter_raw <= 0.0 && t_exit >= 0.0);
      if (t >= 0.0) return t;
    }
    if (t_exit >= tb) return -1.0;
    if (tx <= ty) {
      i += sx;
      if (i < i_lo || i > i_hi) return -1.0;
      ex = tx;
      tx = LineT(gx, i + x_next, s, r.ox, r.inv_dx);
    } else {
      j += sy;
      if (j < j_lo || j > j_hi) return -1.0;
      ey = ty;
      ty = LineT(gy, j + y_next, s, r.oy, r.inv_dy);
    }
  }
}

// The walk's memory hint: prefetch(level, i, j) is called as the walk reaches block (i, j) of pyramid level
// `level` (>= 1), before it reads the block, so that a map can start loading what a descent there would read
// next (MLS: the block's cell records) while the block itself is loaded. It must not change any result.
struct NoPrefetch {
  void operator()(int, int, int) const {}
};

// Walks the blocks of pyramid level `level` (>= 1) between parameters [ta, tb], restricted to the index box
// [i_lo, i_hi] x [j_lo, j_hi] of that level, descending into the blocks whose height range the ray segment can
// touch. Returns the first hit range (>= 0) or a negative value.
template <typename CellHit, typename Prefetch>
double WalkBlocksRuntime(const MapGrid& grid, const ZRangePyramid& pyramid, const GridRay& r, int level, int i_lo,
                         int i_hi, int j_lo, int j_hi, double ta, double tb, const CellHit& cell_hit,
                         const Prefetch& prefetch);

// kLevel > 0 fixes the level at compile time, so that the levels of the usual shallow pyramids inline into one
// function and keep the walk state in registers (a call would spill it: x86-64 saves no floating-point
// registers across calls); kLevel == 0 takes the level at run time.
template <int kLevel, typename CellHit, typename Prefetch = NoPrefetch>
[[gnu::always_inline]] inline double WalkBlocks(const MapGrid& grid, const ZRangePyramid& pyramid, const GridRay& r,
                                                int runtime_level, int i_lo, int i_hi, int j_lo, int j_hi, double ta,
                                                double tb, const CellHit& cell_hit, const Prefetch& prefetch = {}) {
  const int level = kLevel > 0 ? kLevel : runtime_level;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const ZRangePyramid::Level& blocks = pyramid.levels[level - 1];
  const ZRangePyramid::Block* block_data = blocks.blocks.data();
  const double s = blocks.block_m, gx = grid.origin_x_m, gy = grid.origin_y_m;
  const double x_start = r.ox + r.dx * ta, y_start = r.oy + r.dy * ta;
  int i = ClampedFloor((x_start - gx) * blocks.inv_block_m, i_lo, i_hi);
  int j = ClampedFloor((y_start - gy) * blocks.inv_block_m, j_lo, j_hi);
  const int sx = r.step_x, sy = r.step_y;
  const int x_next = sx > 0 ? 1 : 0, y_next = sy > 0 ? 1 : 0;
  double tx = sx != 0 ? LineT(gx, i + x_next, s, r.ox, r.inv_dx) : kInf;
  double ty = sy != 0 ? LineT(gy, j + y_next, s, r.oy, r.inv_dy) : kInf;
  const int f = pyramid.factor;
  const int child_cols = blocks.child_cols, child_rows = blocks.child_rows;
  double t_cur = ta;
  double za = r.oz + r.dz * t_cur;  // ray height at t_cur, carried from the previous block's exit
  const ZRangePyramid::Block* block_ptr = block_data + blocks.Index(i, j);
  const std::ptrdiff_t row_step = static_cast<std::ptrdiff_t>(sy) * blocks.cols;
  for (;;) {
#ifdef SIMLOC_MAP_STATS
    ++g_walk_steps[level];
#endif
    prefetch(level, i, j);
    const double t_exit = std::min(tx, ty);
    const double t_end = std::min(t_exit, tb);
    const ZRangePyramid::Block& block = *block_ptr;
    const double zb = r.oz + r.dz * t_end;
    const double z_lo = std::min(za, zb), z_hi = std::max(za, zb);
    const bool touches = z_hi >= block.min_bottom_m && z_lo <= block.max_top_m &&
                         !(z_lo > block.band_lo_m && z_hi < block.band_hi_m);
    if (touches) {
      const int ci_lo = i * f, ci_hi = std::min(i * f + f - 1, child_cols - 1);
      const int cj_lo = j * f, cj_hi = std::min(j * f + f - 1, child_rows - 1);
      double t;
      if constexpr (kLevel == 1) t = WalkCells(grid, r, ci_lo, ci_hi, cj_lo, cj_hi, t_cur, t_end, cell_hit);
      else if constexpr (kLevel > 1)
        t = WalkBlocks<kLevel - 1>(grid, pyramid, r, level - 1, ci_lo, ci_hi, cj_lo, cj_hi, t_cur, t_end, cell_hit,
                                   prefetch);
      else if (level > 1)
        t = WalkBlocksRuntime(grid, pyramid, r, level - 1, ci_lo, ci_hi, cj_lo, cj_hi, t_cur, t_end, cell_hit,
                              prefetch);
      else
        t = WalkCells(grid, r, ci_lo, ci_hi, cj_lo, cj_hi, t_cur, t_end, cell_hit);
      if (t >= 0.0) return t;
    }
    if (t_exit >= tb) return -1.0;
    // t_end == t_exit here, so the next block starts where this one ended.
    t_cur = t_exit;
    za = zb;
    if (tx <= ty) {
      i += sx;
      if (i < i_lo || i > i_hi) return -1.0;
      block_ptr += sx;
      tx = LineT(gx, i + x_next, s, r.ox, r.inv_dx);
    } else {
      j += sy;
      if (j < j_lo || j > j_hi) return -1.0;
      block_ptr += row_step;
      ty = LineT(gy, j + y_next, s, r.oy, r.inv_dy);
    }
  }
}

template <typename CellHit, typename Prefetch>
[[gnu::noinline]] double WalkBlocksRuntime(const MapGrid& grid, const ZRangePyramid& pyramid, const GridRay& r,
                                           int level, int i_lo, int i_hi, int j_lo, int j_hi, double ta, double tb,
                                           const CellHit& cell_hit, const Prefetch& prefetch) {
  return WalkBlocks<0>(grid, pyramid, r, level, i_lo, i_hi, j_lo, j_hi, ta, tb, cell_hit, prefetch);
}

// Walks the cells the ray touches between parameters [ta, tb] (the cell holding the ray at ta up to the one it
// leaves at or after tb), from the top pyramid level (use_pyramid) or cell by cell.
template <typename CellHit, typename Prefetch = NoPrefetch>
[[gnu::always_inline]] inline double WalkSegment(const MapGrid& grid, const ZRangePyramid& pyramid, const GridRay& r,
                                                 bool use_pyramid, double ta, double tb, const CellHit& cell_hit,
                                                 const Prefetch& prefetch = {}) {
  const int level = use_pyramid ? static_cast<int>(pyramid.levels.size()) : 0;
  const int cols = level > 0 ? pyramid.levels[level - 1].cols : grid.cols;
  const int rows = level > 0 ? pyramid.levels[level - 1].rows : grid.rows;
  switch (level) {
    case 0: return WalkCells(grid, r, 0, cols - 1, 0, rows - 1, ta, tb, cell_hit);
    case 1: return WalkBlocks<1>(grid, pyramid, r, 1, 0, cols - 1, 0, rows - 1, ta, tb, cell_hit, prefetch);
    case 2: return WalkBlocks<2>(grid, pyramid, r, 2, 0, cols - 1, 0, rows - 1, ta, tb, cell_hit, prefetch);
    case 3: return WalkBlocks<3>(grid, pyramid, r, 3, 0, cols - 1, 0, rows - 1, ta, tb, cell_hit, prefetch);
    default: return WalkBlocksRuntime(grid, pyramid, r, level, 0, cols - 1, 0, rows - 1, ta, tb, cell_hit, prefetch);
  }
}

// Casts through the whole grid, from the top pyramid level (use_pyramid) or cell by cell.
template <typename CellHit, typename Prefetch = NoPrefetch>
double WalkGrid(const MapGrid& grid, const ZRangePyramid& pyramid, const GridRay& r, bool use_pyramid,
                const CellHit& cell_hit, const Prefetch& prefetch = {}) {
  return WalkSegment(grid, pyramid, r, use_pyramid, r.t_lo, r.t_hi, cell_hit, prefetch);
}

// The parameter interval [t_in, t_out] of the ray inside the box [x_lo, x_hi] x [y_lo, y_hi] x [z_lo, z_hi]
// (t_in > t_out when it never is); inv_dz = 1 / dz (unused when dz == 0).
inline void BoxInterval(const GridRay& r, double inv_dz, double x_lo, double x_hi, double y_lo, double y_hi,
                        double z_lo, double z_hi, double& t_in, double& t_out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  t_in = -kInf;
  t_out = kInf;
  auto axis = [&](double o, double d, double inv, double lo, double hi) {
    if (d == 0.0) {
      if (o < lo || o > hi) t_in = kInf, t_out = -kInf;
      return;
    }
    double a = (lo - o) * inv, b = (hi - o) * inv;
    if (a > b) std::swap(a, b);
    t_in = std::max(t_in, a);
    t_out = std::min(t_out, b);
  };
  axis(r.ox, r.dx, r.inv_dx, x_lo, x_hi);
  axis(r.oy, r.dy, r.inv_dy, y_lo, y_hi);
  axis(r.oz, r.dz, inv_dz, z_lo, z_hi);
}

// WalkGrid with empty-space jumps: where the clearance grid says the ray is inside an empty box of blocks within
// one slab, it jumps to the box's exit (shrunk by kJumpMarginM, far above rounding, so every point it jumps over
// lies strictly inside the box); elsewhere it walks the cells of the (block, slab) it is in with WalkSegment.
// Every cell the ray touches is either tested by a walk with its own full interval, exactly as WalkGrid tests it,
// or lies in an empty box where the ray cannot hit it, so the ranges equal WalkGrid's bit for bit.
template <typename CellHit>
double WalkGridWithClearance(const MapGrid& grid, const ZRangePyramid& pyramid, const ClearanceGrid& cg,
                             const GridRay& r, const CellHit& cell_hit) {
  constexpr double kJumpMarginM = 1e-6;
  const double inv_dz = r.dz != 0.0 ? 1.0 / r.dz : 0.0;
  const double gx = grid.origin_x_m, gy = grid.origin_y_m, bm = cg.block_m, sm = cg.slab_m;
  double t = r.t_lo, t_probe = r.t_lo;
  for (;;) {
    const double xp = r.ox + r.dx * t_probe, yp = r.oy + r.dy * t_probe, zp = r.oz + r.dz * t_probe;
    const int bi = ClampedFloor((xp - gx) * cg.inv_block_m, 0, cg.cols - 1);
    const int bj = ClampedFloor((yp - gy) * cg.inv_block_m, 0, cg.rows - 1);
    const int k = ClampedFloor((zp - cg.z_base_m) * cg.inv_slab_m, 0, cg.slabs - 1);
    const int c = cg.At(bi, bj, k);
    const double x0 = gx + bi * bm, y0 = gy + bj * bm, z0 = cg.z_base_m + k * sm;
    double t_in, t_out;
    if (c > 0) {
      const double ext = (c - 1) * bm;
      BoxInterval(r, inv_dz, x0 - ext + kJumpMarginM, x0 + bm + ext - kJumpMarginM, y0 - ext + kJumpMarginM,
                  y0 + bm + ext - kJumpMarginM, z0 + kJumpMarginM, z0 + sm - kJumpMarginM, t_in, t_out);
      if (t_in <= t && t_out > t) {
        if (t_out >= r.t_hi) return -1.0;
        // Probe next just past the unshrunk box's exit, where the next block or slab begins.
        double t_in_u, t_out_u;
        BoxInterval(r, inv_dz, x0 - ext, x0 + bm + ext, y0 - ext, y0 + bm + ext, z0, z0 + sm, t_in_u, t_out_u);
        t = t_out;
        t_probe = std::max(t_out_u, t) + kJumpMarginM;
        continue;
      }
    }
    // Walk the cells up to where the ray leaves this (block, slab); at least a little further than t.
    BoxInterval(r, inv_dz, x0, x0 + bm, y0, y0 + bm, z0, z0 + sm, t_in, t_out);
    const double tb = std::min(std::max(t_out, t) + 2.0 * kJumpMarginM, r.t_hi);
    // One block of the clearance grid is about one block of the pyramid's first level: start the walk there.
    const double hit =
        pyramid.levels.empty()
            ? WalkCells(grid, r, 0, grid.cols - 1, 0, grid.rows - 1, t, tb, cell_hit)
            : WalkBlocks<1>(grid, pyramid, r, 1, 0, pyramid.levels[0].cols - 1, 0, pyramid.levels[0].rows - 1, t, tb,
                            cell_hit);
    if (hit >= 0.0) return hit;
    if (tb >= r.t_hi) return -1.0;
    t = tb;
    t_probe = tb;
  }
}

// Range from a CastImpl-style result (negative: no hit) as the Map interface's optional.
inline std::optional<double> RangeOrNone(double t) {
  if (t < 0) return std::nullopt;
  return t;
}

// The shared body of Map::CastBatch: cast(origin, direction, max_range) for every ray in parallel. Each ray is
// independent, so the results equal single casts whatever the thread count.
template <typename CastFn>
void ParallelCast(std::span<const Ray> rays, double max_range_m, std::span<float> ranges_m_out, int threads,
                  const CastFn& cast) {
  const long n = static_cast<long>(std::min(rays.size(), ranges_m_out.size()));
  const int num_threads = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 256) num_threads(num_threads)
  for (long k = 0; k < n; ++k) {
    const Ray& ray = rays[k];
    const double t = cast(ray.origin_m.cast<double>(), ray.direction.cast<double>(),
                          std::min(max_range_m, static_cast<double>(ray.max_range_m)));
    ranges_m_out[k] = t < 0 ? -1.0f : static_cast<float>(t);
  }
}

}  // namespace internal
}  // namespace simloc
