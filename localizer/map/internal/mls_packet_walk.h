// Packet walk of the MLS map: many rays cast at once, eight per SIMD register (AVX-512), each lane running the
// pyramid walk of map_grid.h as a flat state machine (levels as data instead of nested loops), so that the walk
// has no data-dependent branches and a lane that finishes takes the next ray at once. Every lane computes the
// same double operations in the same order as the scalar walk (WalkGrid with the pyramid), tests the same cells
// with the same arguments and so returns bit-identical ranges; the scalar walk stays the fallback on machines
// without AVX-512 (chosen at run time) and the reference the tests compare with.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "localizer/map/internal/map_grid.h"
#include "localizer/map/map.h"

namespace simloc {
struct MlsPatch;
}

namespace simloc::internal {

// Where the ray, inside a cell over [t0, t1] at heights [z_lo, z_hi], enters the occupied interval [bottom, top];
// +inf if never. Starting inside a solid is not entering it. The one definition the scalar and the packet walk
// share, so that both round alike.
[[gnu::always_inline]] inline double IntervalHit(double oz, double dz, double inv_dz, double bottom, double top,
                                                 double t0, double t1, double z_lo, double z_hi, bool origin_in_cell) {
  if (z_hi < bottom || z_lo > top) return std::numeric_limits<double>::infinity();
  if (origin_in_cell && bottom < oz && oz < top) return std::numeric_limits<double>::infinity();
  double t = t0;
  if (dz > 0) t = std::max(t0, (bottom - oz) * inv_dz);
  else if (dz < 0) t = std::max(t0, (top - oz) * inv_dz);
  return std::min(t, t1);
}

// A patch as the walks read it: top and depth (no variance). MlsMap keeps only the patches of multi-patch cells
// in this form, packed in slot order, so that a fan's multi-level cells share cache lines.
struct CastPatch {
  float z_m, depth_m;
};

// What the packet walk reads of an MlsMap (see mls_map.h for the cell records and the tiled slots).
struct PacketCastMap {
  const MapGrid* grid = nullptr;
  const ZRangePyramid* pyramid = nullptr;
  const uint64_t* cast_cells = nullptr;  // per slot: float top (low 32 bits), float depth (high), NaN depth = multi
  const CastPatch* patches = nullptr;    // the multi-patch cells' patches, in slot order
  std::size_t tiles_x = 0;               // 4 x 4 tiles per row of the slot order
  uint32_t count_mask = 0;               // the patch count in a multi-patch record's depth bits
};

// True when this CPU runs the packet walk (AVX-512 F and VL) and `map` fits it (at most 7 pyramid levels,
// indices within 32 bits).
bool PacketWalkUsable(const PacketCastMap& map);

// Casts rays[0 .. n) on the calling thread; out[k] = range or -1 (no hit within min(max_range_m,
// rays[k].max_range_m)), exactly as MlsMap's scalar pyramid walk. Only call when PacketWalkUsable(map).
void PacketCast(const PacketCastMap& map, const Ray* rays, long n, double max_range_m, float* out);

}  // namespace simloc::internal
