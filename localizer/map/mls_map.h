// MlsMap: a multi-level surface map (Triebel et al.; the active-MCL paper): per cell an ascending list of
// patches, each a vertical interval [z_m - depth_m, z_m] that is occupied (depth 0: a horizontal surface).
// So a bridge cell holds the road and the deck, a tree cell the ground and the canopy. Rays hit a patch where
// they pass through its interval while inside its cell (exact DDA over cells). Storage is CSR: per-cell offsets
// into one packed patch array. Immutable after construction.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "localizer/map/internal/map_grid.h"
#include "localizer/map/internal/mls_packet_walk.h"
#include "localizer/map/map.h"

namespace simloc {

struct MlsPatch {
  float z_m = 0.0f;          // top of the occupied interval
  float depth_m = 0.0f;      // vertical extent below the top, >= 0
  float variance_m2 = 0.0f;  // spread of the surface heights that formed the patch
  float bottom_m() const { return z_m - depth_m; }
};

struct MlsMapParams {
  // Builders merge occupied intervals whose vertical gap is below this into one patch. 0.3 m is under the
  // robot's 0.36 m chassis top, so no gap the robot could stand in is closed, yet it swallows sensor noise,
  // bumps, touching primitives and foliage holes that a laser rarely sees through.
  double gap_threshold_m = 0.3;
  // A patch top is drivable when at least this much free space lies above it: the robot with its laser head.
  double clearance_m = 0.6;
  // Patches deeper than this are walls, trunks or buildings: their tops are not ground.
  double max_ground_depth_m = 1.0;
  int pyramid_factor = 4;  // cells per block side per pyramid level
  int pyramid_levels = 3;  // 0 disables the acceleration
  // Empty-space jumps over (block, height slab) boxes (internal::ClearanceGrid): blocks of this many cells per
  // side, slabs of this height; same ranges as the pyramid walk alone. Off: on the campus map it measured 3x
  // slower than the pyramid (docs/benchmarks.md, `bench raycast --compare-walks`). Not stored in map files.
  bool clearance_skip = false;
  int clearance_block_cells = 4;
  double clearance_slab_m = 0.25;
  // CastBatch walks eight rays at once in SIMD lanes (internal/mls_packet_walk.h) where the CPU has AVX-512;
  // same ranges bit for bit as the scalar walk, which is used otherwise (and when this is false). Off by default:
  // x1.2-1.3 rays per CPU second on `bench raycast`'s fans against the scalar walk of session 7, x1.00 against
  // the scalar walk with its cell-record prefetch (session 8), and the MCL tracking update (`bench mcl`: coherent,
  // cached rays, nothing to overlap) measured 1.4-1.6 x slower with it (docs/benchmarks.md, "Issue 15, helper C
  // (session 7)" and "(session 8)"). Not stored in map files.
  bool packet_walk = false;
};

// Where the solid of a cell that holds a vertical face lies inside the cell (builder v5, issue 15): between
// z_full_m and z_top_m the cell's patches occupy only the sub-box [x0, x1] x [y0, y1] of the cell, in 1/255 of
// the cell from its corner (0.4 mm at 0.1 m cells); at and below z_full_m (the ground the face stands on) and at
// and above z_top_m (a ceiling or canopy over it) the whole cell. So a wall face 3.7 cm into a cell, or a 6 cm
// pole, lies where it is instead of at a cell border. 16 bytes, as in map files.
struct MlsFaceBox {
  uint32_t cell = 0;  // row-major cell index (j * cols + i)
  uint8_t x0 = 0, x1 = 255, y0 = 0, y1 = 255;
  float z_full_m = 0.0f;
  float z_top_m = 5e4f;  // nothing over the face: far above any surface
};

// One occupied vertical interval found by a probe (a vertical ray's solid, a cluster of points).
struct ZInterval {
  double bottom_m = 0.0;
  double top_m = 0.0;
};

// Merges intervals whose gaps are below gap_threshold_m into patches, ascending. top: the mean of the
// contributing tops when they differ by less than 5 cm (one smooth surface such as sloped terrain, where the
// mean is the unbiased height), else the highest (an edge, e.g. a wall over the ground: nothing may stick out
// above the patch); depth down to the lowest bottom; variance of the contributing tops.
std::vector<MlsPatch> PatchesFromIntervals(std::vector<ZInterval> intervals, double gap_threshold_m);

class MlsMap final : public Map {
 public:
  // cell_offsets: NumCells() + 1 ascending offsets, patches of cell c are patches[offsets[c] .. offsets[c+1]),
  // ascending and non-overlapping. face_boxes: strictly ascending cells, each holding patches. Throws InputError
  // when inconsistent, and when params.packet_walk is set with face boxes (the packet walk does not know them).
  MlsMap(const MapGrid& grid, const MlsMapParams& params, std::vector<uint32_t> cell_offsets,
         std::vector<MlsPatch> patches, std::vector<MlsFaceBox> face_boxes = {});
  // Convenience for code and tests that build per-cell lists (grid order).
  static MlsMap FromCells(const MapGrid& grid, const MlsMapParams& params,
                          const std::vector<std::vector<MlsPatch>>& cells);

  std::optional<double> Cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                             double max_range_m) const override;
  void CastBatch(std::span<const Ray> rays, double max_range_m, std::span<float> ranges_m_out,
                 int threads) const override;
  std::vector<double> GroundHeights(double x_m, double y_m) const override;
  MapBounds Bounds() const override;
  std::string Kind() const override { return "mls"; }

  // Same model without the pyramid, cell by cell; tests compare the two.
  std::optional<double> CastPlain(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                                  double max_range_m) const;

  std::span<const MlsPatch> Patches(int i, int j) const {
    const std::size_t c = Slot(i, j);
    return {patches_.data() + offsets_[c], patches_.data() + offsets_[c + 1]};
  }
  // Patches of the cell containing (x, y); empty outside the map.
  std::span<const MlsPatch> PatchesAt(double x_m, double y_m) const;

  const MapGrid& grid() const { return grid_; }
  const MlsMapParams& params() const { return params_; }
  // The storage in row-major CSR (as the constructor takes it and map files hold it); copies.
  std::vector<uint32_t> cell_offsets() const;
  std::vector<MlsPatch> patches() const;
  // The face boxes, ascending by cell (as the constructor takes them and map files hold them).
  const std::vector<MlsFaceBox>& face_boxes() const { return face_boxes_; }
  std::size_t NumPatches() const { return patches_.size(); }
  std::size_t OccupiedCells() const;
  std::size_t MultiLevelCells() const;  // cells with more than one patch
  std::size_t MemoryBytes() const;
  // True when CastBatch takes the packet walk (params().packet_walk, this CPU and this map allow it).
  bool UsesPacketWalk() const;

 private:
  enum class Walk { kPlain, kPyramid, kClearance };
  double CastImpl(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction, double max_range_m,
                  Walk walk) const;
  // The ray test of a cell flagged as holding a face box (out of the walk's common path).
  [[gnu::noinline]] double FaceCellHit(std::size_t slot, int i, int j, const Eigen::Vector3d& o,
                                       const Eigen::Vector3d& d, double t0, double t1, bool origin_in_cell) const;
  Walk FastestWalk() const { return clearance_.empty() ? Walk::kPyramid : Walk::kClearance; }

  // In memory the cells are stored in 4 x 4 tiles (slot = tile * 16 + cell in tile), so the cells a fan of
  // beams touches near each other share cache lines; the grid is padded to whole tiles with empty cells.
  static constexpr int kTile = 4;
  // Indices are never negative, so unsigned arithmetic turns / and % into shifts and masks.
  std::size_t Slot(int i, int j) const {
    const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
    return ((uj / kTile) * tiles_x_ + ui / kTile) * (kTile * kTile) + (uj % kTile) * kTile + ui % kTile;
  }

  MapGrid grid_;
  MlsMapParams params_;
  std::size_t tiles_x_ = 0;
  std::vector<uint32_t> offsets_;  // per slot, NumSlots + 1
  std::vector<MlsPatch, internal::HugePageAllocator<MlsPatch>> patches_;  // in slot order
  // Per slot, what the ray test needs in one 8-byte load: the single patch's top and depth (most cells), top
  // -inf for empty cells, or, for cells with several patches, depth a quiet NaN whose payload holds the patch
  // count and top the bits of the index of the first patch in cast_patches_ (so the walk reads no offsets).
  // The sign bit of depth flags a cell with a face box (-depth, or a NaN with the sign set): the walk then takes
  // FaceCellHit, which finds the slot's face cell.
  struct CastCell {
    float top_m, depth_m;
  };
  static constexpr uint32_t kCountMask = (1u << 22) - 1;  // the payload bits of a quiet float NaN
  static CastCell MultiPatchCell(uint32_t first_patch, uint32_t count);
  std::vector<CastCell, internal::HugePageAllocator<CastCell>> cast_cells_;
  // Top and depth of the patches of multi-patch cells only, in slot order: the walk's second load for such a
  // cell. Packed apart from the single-patch cells' patches (which the walk never reads: their record holds
  // them), the multi-level cells a ray crosses lie in a few cache lines (a third of the campus walk's samples
  // were these two loads missing the cache, docs/benchmarks.md).
  std::vector<internal::CastPatch, internal::HugePageAllocator<internal::CastPatch>> cast_patches_;
  // Per 4 x 4 tile, the index in cast_patches_ of its first multi-patch cell's patches (tiles + 1 entries), so
  // that the walk can prefetch a tile's patches with its cell records.
  std::vector<uint32_t> tile_first_cast_patch_;
  // The flagged slots, ascending, and for each its sub-box in 1/255 of the cell and z_full_m (a few ten thousand
  // cells on the campus: a binary search on a hit-or-near-hit cell costs less than a per-slot array's memory).
  struct FaceCell {
    uint8_t x0, x1, y0, y1;
    float z_full_m, z_top_m;
  };
  std::vector<std::size_t> face_slots_;
  std::vector<FaceCell> face_cells_;
  std::vector<MlsFaceBox> face_boxes_;  // as given, for saving
  internal::ZRangePyramid pyramid_;
  internal::ClearanceGrid clearance_;  // empty when params_.clearance_skip is false or nothing is occupied
  internal::PacketCastMap PacketView() const;
};

}  // namespace simloc
