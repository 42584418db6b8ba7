// ElevationMap: highest-surface grid and exact ray casting under its column model (see elevation_map.h).
#include "localizer/map/elevation_map.h"

#include <cmath>
#include <limits>

#include "localizer/common/input_error.h"

namespace simloc {

ElevationMap::ElevationMap(const MapGrid& grid, std::vector<float> heights_m, const ElevationMapParams& params)
    : grid_(grid), params_(params), heights_m_(std::move(heights_m)) {
  if (const auto error = GridRangeError(grid_)) throw InputError("", 0, error->first, error->second);
  if (grid_.cols <= 0 || grid_.rows <= 0) throw InputError("", 0, "dims", "elevation map has no cells");
  if (heights_m_.size() != grid_.NumCells())
    throw InputError("", 0, "heights", "elevation map holds " + std::to_string(heights_m_.size()) +
                                           " heights for " + std::to_string(grid_.NumCells()) + " cells");
  std::vector<float> bottom(heights_m_.size()), top(heights_m_.size());
  for (std::size_t c = 0; c < heights_m_.size(); ++c) {
    const float h = heights_m_[c];
    if (!std::isnan(h) && !(std::abs(h) <= kMaxMapAbsHeightM))
      throw InputError("", 0, "heights",
                       "elevation map height " + std::to_string(h) + " m of cell " + std::to_string(c) +
                           " is infinite or beyond +-" + std::to_string(static_cast<int>(kMaxMapAbsHeightM)) + " m");
    const bool known = !std::isnan(h);
    bottom[c] = known ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
    top[c] = known ? h : -std::numeric_limits<float>::infinity();
  }
  pyramid_ = internal::BuildZRangePyramid(grid_, bottom, top, params_.pyramid_factor, params_.pyramid_levels);
}

double ElevationMap::CastImpl(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range_m,
                              bool use_pyramid) const {
  const auto ray = internal::PrepareRay(grid_, o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), max_range_m,
                                        -std::numeric_limits<double>::infinity(),
                                        double(pyramid_.global_max_top_m) + internal::kSkipSlackM);
  if (!ray) return -1.0;
  const float* heights = heights_m_.data();
  const int cols = grid_.cols;
  const double oz = o.z(), dz = d.z();
  // Under an overhang (the origin below the top of its own cell: a sensor beneath a canopy, eaves or a deck
  // that the map only knows from above) the ray passes under every column it stays below, contiguously from the
  // origin; the first cell in which it reaches the top ends the cover, and from there on columns are solid. The
  // walk hands the cells over in ray order, each with its own [t0, t1]; a gap between one cell's t1 and the
  // next one's t0 means the pyramid skipped blocks the ray passed above, so the cover ended there.
  bool covered = false;
  double cover_t1 = 0.0;
  auto cell_hit = [heights, cols, oz, dz, &covered, &cover_t1](int i, int j, double t0, double t1,
                                                                bool origin_in_cell) -> double {
    const double h = heights[static_cast<std::size_t>(j) * cols + i];
    const double z0 = oz + dz * t0, z1 = oz + dz * t1;
    if (origin_in_cell) {
      if (!std::isnan(h) && oz < h) {
        // Starting inside a column is not entering it; the cover goes on if the ray leaves the cell below its top.
        covered = z1 < h;
        cover_t1 = t1;
        return -1.0;
      }
      covered = false;
    } else if (covered) {
      const bool contiguous = std::abs(t0 - cover_t1) <= 1e-9 * (1.0 + std::abs(t0));
      covered = false;
      if (contiguous && !std::isnan(h)) {
        if (std::max(z0, z1) < h) {  // still under the overhang
          covered = true;
          cover_t1 = t1;
          return -1.0;
        }
        if (z0 < h) return -1.0;  // rises out of the cover through this cell's top
      }
    }
    if (std::isnan(h)) return -1.0;
    if (z0 <= h) return t0;  // through a side face (or the top exactly at the entry)
    if (z1 <= h) return std::clamp((h - oz) / dz, t0, t1);  // down through the top face
    return -1.0;
  };
  return internal::WalkGrid(grid_, pyramid_, *ray, use_pyramid, cell_hit);
}

std::optional<double> ElevationMap::Cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                                         double max_range_m) const {
  return internal::RangeOrNone(CastImpl(origin_m, direction, max_range_m, true));
}

std::optional<double> ElevationMap::CastPlain(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                                              double max_range_m) const {
  return internal::RangeOrNone(CastImpl(origin_m, direction, max_range_m, false));
}

void ElevationMap::CastBatch(std::span<const Ray> rays, double max_range_m, std::span<float> ranges_m_out,
                             int threads) const {
  internal::ParallelCast(rays, max_range_m, ranges_m_out, threads,
                         [this](const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r) {
                           return CastImpl(o, d, r, true);
                         });
}

std::vector<double> ElevationMap::GroundHeights(double x_m, double y_m) const {
  const auto cell = grid_.CellOf(x_m, y_m);
  if (!cell) return {};
  const float h = HeightAt(cell->first, cell->second);
  if (std::isnan(h)) return {};
  return {double(h)};
}

MapBounds ElevationMap::Bounds() const {
  return {grid_.origin_x_m, grid_.origin_y_m, grid_.max_x_m(), grid_.max_y_m()};
}

std::size_t ElevationMap::KnownCells() const {
  std::size_t n = 0;
  for (float h : heights_m_) n += std::isnan(h) ? 0 : 1;
  return n;
}

std::size_t ElevationMap::MemoryBytes() const {
  return sizeof(*this) + heights_m_.capacity() * sizeof(float) + pyramid_.MemoryBytes();
}

}  // namespace simloc
