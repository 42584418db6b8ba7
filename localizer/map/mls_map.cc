// MlsMap: CSR multi-level surface map, patch formation and exact ray casting (see mls_map.h).
#include "localizer/map/mls_map.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "localizer/common/input_error.h"

namespace simloc {

// A cluster whose tops differ by less than this is one smooth surface (terrain, a slab): its mean height is the
// better estimate. Larger spreads mean an edge (a wall over the ground): keep the highest so nothing sticks out.
constexpr double kSmoothSurfaceM = 0.05;

std::vector<MlsPatch> PatchesFromIntervals(std::vector<ZInterval> intervals, double gap_threshold_m) {
  std::vector<MlsPatch> patches;
  if (intervals.empty()) return patches;
  std::sort(intervals.begin(), intervals.end(),
            [](const ZInterval& a, const ZInterval& b) { return a.bottom_m < b.bottom_m || (a.bottom_m == b.bottom_m && a.top_m < b.top_m); });
  std::size_t k = 0;
  while (k < intervals.size()) {
    double bottom = intervals[k].bottom_m, top = intervals[k].top_m, lowest_top = top;
    double sum = intervals[k].top_m, sum_sq = intervals[k].top_m * intervals[k].top_m;
    int n = 1;
    std::size_t m = k + 1;
    for (; m < intervals.size() && (intervals[m].bottom_m <= top || intervals[m].bottom_m - top < gap_threshold_m); ++m) {
      top = std::max(top, intervals[m].top_m);
      lowest_top = std::min(lowest_top, intervals[m].top_m);
      sum += intervals[m].top_m;
      sum_sq += intervals[m].top_m * intervals[m].top_m;
      ++n;
    }
    const double mean = sum / n;
    const double variance = std::max(0.0, sum_sq / n - mean * mean);
    if (top - lowest_top < kSmoothSurfaceM) top = mean;
    patches.push_back({static_cast<float>(top), static_cast<float>(top - bottom), static_cast<float>(variance)});
    k = m;
  }
  return patches;
}

MlsMap::CastCell MlsMap::MultiPatchCell(uint32_t first_patch, uint32_t count) {
  if (count > kCountMask)
    throw InputError("", 0, "offsets", "an MLS cell holds " + std::to_string(count) + " patches (at most " +
                                           std::to_string(kCountMask) + ")");
  return {std::bit_cast<float>(first_patch), std::bit_cast<float>(0x7fc00000u | count)};
}

MlsMap::MlsMap(const MapGrid& grid, const MlsMapParams& params, std::vector<uint32_t> cell_offsets,
               std::vector<MlsPatch> patches, std::vector<MlsFaceBox> face_boxes)
    : grid_(grid),
      params_(params),
      offsets_(std::move(cell_offsets)),
      patches_(patches.begin(), patches.end()),
      face_boxes_(std::move(face_boxes)) {
  if (const auto error = GridRangeError(grid_)) throw InputError("", 0, error->first, error->second);
  if (grid_.cols <= 0 || grid_.rows <= 0) throw InputError("", 0, "dims", "MLS map has no cells");
  const std::size_t n = grid_.NumCells();
  if (offsets_.size() != n + 1 || offsets_.front() != 0 || offsets_.back() != patches_.size())
    throw InputError("", 0, "offsets", "MLS cell offsets do not match the cell and patch counts");
  // Check every offset before any patch is read: a corrupt file must not index past the patch array.
  for (std::size_t c = 0; c < n; ++c) {
    if (offsets_[c + 1] < offsets_[c]) throw InputError("", 0, "offsets", "MLS cell offsets are not ascending");
  }
  for (std::size_t k = 0; k < face_boxes_.size(); ++k) {
    const MlsFaceBox& f = face_boxes_[k];
    const std::string which = "MLS face box " + std::to_string(k) + " (cell " + std::to_string(f.cell) + ")";
    if (f.cell >= n || (k > 0 && f.cell <= face_boxes_[k - 1].cell))
      throw InputError("", 0, "face_boxes", which + ": cells must be inside the grid and strictly ascending");
    if (offsets_[f.cell + 1] == offsets_[f.cell]) throw InputError("", 0, "face_boxes", which + " is on an empty cell");
    if (f.x0 > f.x1 || f.y0 > f.y1) throw InputError("", 0, "face_boxes", which + " has an empty sub-box");
    if (!(std::abs(f.z_full_m) <= kMaxMapAbsHeightM) || !(std::abs(f.z_top_m) <= kMaxMapAbsHeightM) ||
        !(f.z_full_m <= f.z_top_m))
      throw InputError("", 0, "face_boxes",
                       which + " has a non-finite or out-of-range z_full_m or z_top_m, or z_full_m above z_top_m");
  }
  if (params_.packet_walk && !face_boxes_.empty())
    throw InputError("", 0, "packet_walk",
                     "the packet walk does not support MLS face boxes (builder v5 maps); set packet_walk to false");
  std::vector<float> bottom(n, std::numeric_limits<float>::infinity());
  std::vector<float> top(n, -std::numeric_limits<float>::infinity());
  // Free band of a cell: between its lowest patch and the next one (everything when empty).
  std::vector<float> band_lo(n, -std::numeric_limits<float>::infinity());
  std::vector<float> band_hi(n, std::numeric_limits<float>::infinity());
  for (std::size_t c = 0; c < n; ++c) {
    if (offsets_[c + 1] > offsets_[c]) {
      band_lo[c] = patches_[offsets_[c]].z_m;
      if (offsets_[c + 1] - offsets_[c] > 1) band_hi[c] = patches_[offsets_[c] + 1].bottom_m();
    }
    for (uint32_t p = offsets_[c]; p < offsets_[c + 1]; ++p) {
      const MlsPatch& patch = patches_[p];
      // Finite is not enough: a height of 1e30 m poisons every pyramid level above it.
      if (!(std::abs(patch.z_m) <= kMaxMapAbsHeightM) || !(patch.depth_m >= 0 && patch.depth_m <= kMaxMapAbsHeightM) ||
          !(patch.variance_m2 >= 0 && patch.variance_m2 <= kMaxMapVarianceM2))
        throw InputError("", 0, "patches",
                         "MLS patch " + std::to_string(p) + " has a non-finite, negative or out-of-range value (z " +
                             std::to_string(patch.z_m) + " m, depth " + std::to_string(patch.depth_m) + " m, variance " +
                             std::to_string(patch.variance_m2) + " m^2)");
      if (p > offsets_[c] && patch.bottom_m() < patches_[p - 1].z_m)
        throw InputError("", 0, "patches", "MLS patches of cell " + std::to_string(c) + " overlap or are unsorted");
      bottom[c] = std::min(bottom[c], patch.bottom_m());
      top[c] = std::max(top[c], patch.z_m);
    }
  }
  pyramid_ = internal::BuildZRangePyramid(grid_, bottom, top, params_.pyramid_factor, params_.pyramid_levels, band_lo,
                                          band_hi);
  if (params_.clearance_skip && pyramid_.global_min_bottom_m <= pyramid_.global_max_top_m) {
    std::vector<float> patch_bottom(patches_.size()), patch_top(patches_.size());
    for (std::size_t p = 0; p < patches_.size(); ++p) {
      patch_bottom[p] = patches_[p].bottom_m();
      patch_top[p] = patches_[p].z_m;
    }
    clearance_ = internal::BuildClearanceGrid(grid_, offsets_, patch_bottom, patch_top, params_.clearance_block_cells,
                                              params_.clearance_slab_m, pyramid_.global_min_bottom_m,
                                              pyramid_.global_max_top_m);
  }

  // Row-major CSR -> tiled CSR.
  tiles_x_ = static_cast<std::size_t>((grid_.cols + kTile - 1) / kTile);
  const std::size_t tiles_y = static_cast<std::size_t>((grid_.rows + kTile - 1) / kTile);
  const std::size_t slots = tiles_x_ * tiles_y * kTile * kTile;
  std::vector<uint32_t> tiled_offsets(slots + 1, 0);
  for (int j = 0; j < grid_.rows; ++j)
    for (int i = 0; i < grid_.cols; ++i) {
      const std::size_t c = grid_.Index(i, j);
      tiled_offsets[Slot(i, j) + 1] = offsets_[c + 1] - offsets_[c];
    }
  for (std::size_t k = 0; k < slots; ++k) tiled_offsets[k + 1] += tiled_offsets[k];
  std::vector<MlsPatch, internal::HugePageAllocator<MlsPatch>> tiled_patches(patches_.size());
  for (int j = 0; j < grid_.rows; ++j)
    for (int i = 0; i < grid_.cols; ++i) {
      const std::size_t c = grid_.Index(i, j);
      std::copy(patches_.begin() + offsets_[c], patches_.begin() + offsets_[c + 1],
                tiled_patches.begin() + tiled_offsets[Slot(i, j)]);
    }
  offsets_ = std::move(tiled_offsets);
  patches_ = std::move(tiled_patches);
  cast_cells_.resize(slots);
  std::size_t multi_patches = 0;
  for (std::size_t k = 0; k < slots; ++k) {
    const uint32_t count = offsets_[k + 1] - offsets_[k];
    if (count > 1) multi_patches += count;
  }
  cast_patches_.reserve(multi_patches);
  tile_first_cast_patch_.assign(slots / (kTile * kTile) + 1, 0);
  for (std::size_t k = 0; k < slots; ++k) {
    if (k % (kTile * kTile) == 0) tile_first_cast_patch_[k / (kTile * kTile)] = static_cast<uint32_t>(cast_patches_.size());
    const uint32_t count = offsets_[k + 1] - offsets_[k];
    if (count == 0) cast_cells_[k] = {-std::numeric_limits<float>::infinity(), 0.0f};
    else if (count == 1) cast_cells_[k] = {patches_[offsets_[k]].z_m, patches_[offsets_[k]].depth_m};
    else {
      cast_cells_[k] = MultiPatchCell(static_cast<uint32_t>(cast_patches_.size()), count);
      for (uint32_t p = offsets_[k]; p < offsets_[k + 1]; ++p) cast_patches_.push_back({patches_[p].z_m, patches_[p].depth_m});
    }
  }
  tile_first_cast_patch_.back() = static_cast<uint32_t>(cast_patches_.size());
  std::vector<std::pair<std::size_t, FaceCell>> faces;
  faces.reserve(face_boxes_.size());
  for (const MlsFaceBox& f : face_boxes_) {
    const int i = static_cast<int>(f.cell % static_cast<uint32_t>(grid_.cols));
    const int j = static_cast<int>(f.cell / static_cast<uint32_t>(grid_.cols));
    const std::size_t k = Slot(i, j);
    faces.push_back({k, FaceCell{f.x0, f.x1, f.y0, f.y1, f.z_full_m, f.z_top_m}});
    cast_cells_[k].depth_m = std::bit_cast<float>(std::bit_cast<uint32_t>(cast_cells_[k].depth_m) | 0x80000000u);
  }
  std::sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [k, f] : faces) {
    face_slots_.push_back(k);
    face_cells_.push_back(f);
  }
}

std::vector<uint32_t> MlsMap::cell_offsets() const {
  std::vector<uint32_t> out;
  out.reserve(grid_.NumCells() + 1);
  out.push_back(0);
  for (int j = 0; j < grid_.rows; ++j)
    for (int i = 0; i < grid_.cols; ++i) {
      const std::size_t s = Slot(i, j);
      out.push_back(out.back() + offsets_[s + 1] - offsets_[s]);
    }
  return out;
}

std::vector<MlsPatch> MlsMap::patches() const {
  std::vector<MlsPatch> out;
  out.reserve(patches_.size());
  for (int j = 0; j < grid_.rows; ++j)
    for (int i = 0; i < grid_.cols; ++i) {
      const auto cell = Patches(i, j);
      out.insert(out.end(), cell.begin(), cell.end());
    }
  return out;
}

MlsMap MlsMap::FromCells(const MapGrid& grid, const MlsMapParams& params,
                         const std::vector<std::vector<MlsPatch>>& cells) {
  std::vector<uint32_t> offsets;
  offsets.reserve(cells.size() + 1);
  offsets.push_back(0);
  std::vector<MlsPatch> patches;
  for (const auto& cell : cells) {
    patches.insert(patches.end(), cell.begin(), cell.end());
    offsets.push_back(static_cast<uint32_t>(patches.size()));
  }
  return MlsMap(grid, params, std::move(offsets), std::move(patches));
}

double MlsMap::CastImpl(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range_m, Walk walk) const {
  const auto ray = internal::PrepareRay(grid_, o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), max_range_m,
                                        double(pyramid_.global_min_bottom_m) - internal::kSkipSlackM,
                                        double(pyramid_.global_max_top_m) + internal::kSkipSlackM);
  if (!ray) return -1.0;
  const internal::CastPatch* patches = cast_patches_.data();
  const double oz = o.z(), dz = d.z();
  const double inv_dz = dz != 0.0 ? 1.0 / dz : 0.0;
  const CastCell* cast_cells = cast_cells_.data();
  auto interval_hit = [oz, dz, inv_dz](double bottom, double top, double t0, double t1, double z_lo, double z_hi,
                                       bool origin_in_cell) __attribute__((always_inline)) -> double {
    return internal::IntervalHit(oz, dz, inv_dz, bottom, top, t0, t1, z_lo, z_hi, origin_in_cell);
  };
  // Inlined into the walk: a call would spill the walk's state (x86-64 saves no floating-point registers).
  auto cell_hit = [=, &o, &d, this](int i, int j, double t0, double t1, bool origin_in_cell) __attribute__((always_inline)) -> double {
    const std::size_t c = Slot(i, j);
    const CastCell cell = cast_cells[c];
    const double z0 = oz + dz * t0, z1 = oz + dz * t1;
    const double z_lo = std::min(z0, z1), z_hi = std::max(z0, z1);
    double best = std::numeric_limits<double>::infinity();
    const uint32_t depth_bits = std::bit_cast<uint32_t>(cell.depth_m);
    // A face box (sign bit of depth) is rare: its test is out of line.
    if (depth_bits >> 31) [[unlikely]]
      return FaceCellHit(c, i, j, o, d, t0, t1, origin_in_cell);
    if (!std::isnan(cell.depth_m)) {
      const double top = cell.top_m;
      best = interval_hit(top - double(cell.depth_m), top, t0, t1, z_lo, z_hi, origin_in_cell);
    } else {
      // The cell record itself says where its patches are: no dependent load of the offsets.
      const uint32_t first = std::bit_cast<uint32_t>(cell.top_m);
      const uint32_t end = first + (depth_bits & kCountMask);
      for (uint32_t p = first; p < end; ++p) {
        const double top = patches[p].z_m, bottom = top - double(patches[p].depth_m);
        best = std::min(best, interval_hit(bottom, top, t0, t1, z_lo, z_hi, origin_in_cell));
      }
    }
    return best < std::numeric_limits<double>::infinity() ? best : -1.0;
  };
  if (walk == Walk::kClearance) return internal::WalkGridWithClearance(grid_, pyramid_, clearance_, *ray, cell_hit);
  // Reaching a level-1 block, start loading its cell records (its 4 x 4 tile: two cache lines) together with
  // the block itself: a descent then finds them on the way (the records' cache misses were a fifth of the walk's
  // samples, docs/benchmarks.md). The tile is the block when the pyramid's factor is kTile.
  const bool tile_blocks = pyramid_.factor == kTile;
  const std::size_t tiles_x = tiles_x_;
  // And the first cache line of the tile's multi-patch cells' patches, if it has any.
  const uint32_t* tile_first = tile_first_cast_patch_.data();
  auto prefetch = [cast_cells, patches, tile_first, tile_blocks, tiles_x](int level, int i, int j)
                      __attribute__((always_inline)) {
    if (level != 1 || !tile_blocks) return;
    const std::size_t t = static_cast<std::size_t>(j) * tiles_x + static_cast<std::size_t>(i);
    const CastCell* tile = cast_cells + t * (kTile * kTile);
    __builtin_prefetch(tile);
    __builtin_prefetch(tile + 8);
    const uint32_t first = tile_first[t];
    if (tile_first[t + 1] != first) __builtin_prefetch(patches + first);
  };
  return internal::WalkGrid(grid_, pyramid_, *ray, walk == Walk::kPyramid, cell_hit, prefetch);
}

double MlsMap::FaceCellHit(std::size_t slot, int i, int j, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                           double t0, double t1, bool origin_in_cell) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const FaceCell& f =
      face_cells_[std::lower_bound(face_slots_.begin(), face_slots_.end(), slot) - face_slots_.begin()];
  const double oz = o.z(), dz = d.z();
  const double inv_dz = dz != 0.0 ? 1.0 / dz : 0.0;
  // The ray's parameters inside the sub-box's footprint, within the cell's [t0, t1].
  const double q = grid_.cell_m / 255.0;
  const double cx = grid_.origin_x_m + i * grid_.cell_m, cy = grid_.origin_y_m + j * grid_.cell_m;
  double u0 = t0, u1 = t1;
  bool origin_in_box = origin_in_cell;
  // Only the sub-box's sides inside the cell clip: a side on the cell border is the cell's, whose [t0, t1] the
  // walk already gives (recomputing the border here could round a ray along it out of the cell).
  auto clip = [&](double origin, double dir, double side, bool is_lo) {
    if (is_lo ? origin < side : origin > side) origin_in_box = false;
    if (dir == 0.0) {
      if (is_lo ? origin < side : origin > side) u0 = kInf, u1 = -kInf;
      return;
    }
    const double t = (side - origin) / dir;
    if ((dir > 0) == is_lo) u0 = std::max(u0, t);
    else u1 = std::min(u1, t);
  };
  if (f.x0 > 0) clip(o.x(), d.x(), cx + f.x0 * q, true);
  if (f.x1 < 255) clip(o.x(), d.x(), cx + f.x1 * q, false);
  if (f.y0 > 0) clip(o.y(), d.y(), cy + f.y0 * q, true);
  if (f.y1 < 255) clip(o.y(), d.y(), cy + f.y1 * q, false);
  const double z0 = oz + dz * t0, z1 = oz + dz * t1;
  const double z_lo = std::min(z0, z1), z_hi = std::max(z0, z1);
  const double w0 = oz + dz * u0, w1 = oz + dz * u1;
  const double zb_lo = std::min(w0, w1), zb_hi = std::max(w0, w1);
  const double z_full = f.z_full_m, z_top = f.z_top_m;
  double best = kInf;
  auto test = [&](double bottom, double top) {
    // At and below z_full and at and above z_top the patch fills the cell, between them the sub-box only.
    if (bottom <= z_full)
      best = std::min(best, internal::IntervalHit(oz, dz, inv_dz, bottom, std::min(top, z_full), t0, t1, z_lo, z_hi,
                                                  origin_in_cell));
    if (top > z_full && bottom < z_top && u0 <= u1)
      best = std::min(best, internal::IntervalHit(oz, dz, inv_dz, std::max(bottom, z_full), std::min(top, z_top), u0,
                                                  u1, zb_lo, zb_hi, origin_in_box));
    if (top > z_top)
      best = std::min(best, internal::IntervalHit(oz, dz, inv_dz, std::max(bottom, z_top), top, t0, t1, z_lo, z_hi,
                                                  origin_in_cell));
  };
  const CastCell cell = cast_cells_[slot];
  const float depth = std::bit_cast<float>(std::bit_cast<uint32_t>(cell.depth_m) & 0x7fffffffu);
  if (!std::isnan(depth)) {
    test(double(cell.top_m) - double(depth), cell.top_m);
  } else {
    const uint32_t first = std::bit_cast<uint32_t>(cell.top_m);
    const uint32_t end = first + (std::bit_cast<uint32_t>(depth) & kCountMask);
    for (uint32_t p = first; p < end; ++p) test(double(cast_patches_[p].z_m) - double(cast_patches_[p].depth_m), cast_patches_[p].z_m);
  }
  return best < kInf ? best : -1.0;
}

std::optional<double> MlsMap::Cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                                   double max_range_m) const {
  return internal::RangeOrNone(CastImpl(origin_m, direction, max_range_m, FastestWalk()));
}

std::optional<double> MlsMap::CastPlain(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                                        double max_range_m) const {
  return internal::RangeOrNone(CastImpl(origin_m, direction, max_range_m, Walk::kPlain));
}

internal::PacketCastMap MlsMap::PacketView() const {
  internal::PacketCastMap view;
  view.grid = &grid_;
  view.pyramid = &pyramid_;
  static_assert(sizeof(CastCell) == sizeof(uint64_t));
  view.cast_cells = reinterpret_cast<const uint64_t*>(cast_cells_.data());
  view.patches = cast_patches_.data();
  view.tiles_x = tiles_x_;
  view.count_mask = kCountMask;
  return view;
}

bool MlsMap::UsesPacketWalk() const {
  return params_.packet_walk && face_boxes_.empty() && FastestWalk() == Walk::kPyramid &&
         internal::PacketWalkUsable(PacketView());
}

void MlsMap::CastBatch(std::span<const Ray> rays, double max_range_m, std::span<float> ranges_m_out,
                       int threads) const {
  if (UsesPacketWalk()) {
    // Chunks of rays, each walked eight at a time on one thread; every ray's range is independent of the chunk
    // and of the thread, so the results equal single casts whatever the thread count.
    const internal::PacketCastMap view = PacketView();
    const long n = static_cast<long>(std::min(rays.size(), ranges_m_out.size()));
    constexpr long kChunk = 256;
    const long chunks = (n + kChunk - 1) / kChunk;
    const int num_threads = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(num_threads)
    for (long c = 0; c < chunks; ++c) {
      const long first = c * kChunk;
      internal::PacketCast(view, rays.data() + first, std::min(kChunk, n - first), max_range_m,
                           ranges_m_out.data() + first);
    }
    return;
  }
  internal::ParallelCast(rays, max_range_m, ranges_m_out, threads,
                         [this, walk = FastestWalk()](const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r) {
                           return CastImpl(o, d, r, walk);
                         });
}

std::span<const MlsPatch> MlsMap::PatchesAt(double x_m, double y_m) const {
  const auto cell = grid_.CellOf(x_m, y_m);
  if (!cell) return {};
  return Patches(cell->first, cell->second);
}

std::vector<double> MlsMap::GroundHeights(double x_m, double y_m) const {
  std::vector<double> heights;
  const auto patches = PatchesAt(x_m, y_m);
  for (std::size_t k = 0; k < patches.size(); ++k) {
    const double free_above_m =
        k + 1 < patches.size() ? double(patches[k + 1].bottom_m()) - patches[k].z_m : std::numeric_limits<double>::infinity();
    if (free_above_m >= params_.clearance_m && patches[k].depth_m <= params_.max_ground_depth_m)
      heights.push_back(patches[k].z_m);
  }
  return heights;
}

MapBounds MlsMap::Bounds() const { return {grid_.origin_x_m, grid_.origin_y_m, grid_.max_x_m(), grid_.max_y_m()}; }

std::size_t MlsMap::OccupiedCells() const {
  std::size_t n = 0;
  for (std::size_t c = 0; c + 1 < offsets_.size(); ++c) n += offsets_[c + 1] > offsets_[c] ? 1 : 0;
  return n;
}

std::size_t MlsMap::MultiLevelCells() const {
  std::size_t n = 0;
  for (std::size_t c = 0; c + 1 < offsets_.size(); ++c) n += offsets_[c + 1] - offsets_[c] > 1 ? 1 : 0;
  return n;
}

std::size_t MlsMap::MemoryBytes() const {
  return sizeof(*this) + offsets_.capacity() * sizeof(uint32_t) + patches_.capacity() * sizeof(MlsPatch) +
         cast_cells_.capacity() * sizeof(CastCell) + cast_patches_.capacity() * sizeof(internal::CastPatch) +
         tile_first_cast_patch_.capacity() * sizeof(uint32_t) + face_cells_.capacity() * sizeof(FaceCell) + face_slots_.capacity() * sizeof(std::size_t) +
         face_boxes_.capacity() * sizeof(MlsFaceBox) + pyramid_.MemoryBytes() + clearance_.MemoryBytes();
}

}  // namespace simloc
