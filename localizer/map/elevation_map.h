// ElevationMap: the 2.5-D aerial elevation map of the COAG paper: one height per cell, the highest surface seen
// from above (NaN = unknown). Its model: every known cell is a solid column from -infinity up to its height, so
// a ray hits the first column it enters below the top, through the top face or a side face. A ray that starts
// inside a column (a sensor under a canopy, eaves or a deck the map only knows from above) passes under that
// overhang: it goes through every column it stays below, contiguously from its origin, and only the columns it
// enters after it first reached a cell's top (free space) are solid for it. (Before: only the origin's own
// cell was exempt, so under a canopy spanning many cells every beam "hit" the neighbouring cell at ~0.2 m.)
// Immutable after construction.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "localizer/map/internal/map_grid.h"
#include "localizer/map/map.h"

namespace simloc {

struct ElevationMapParams {
  int pyramid_factor = 4;  // cells per block side per pyramid level
  int pyramid_levels = 3;  // 0 disables the acceleration (every ray walks cell by cell)
};

class ElevationMap final : public Map {
 public:
  // heights_m: grid.NumCells() values, row-major (j * cols + i), NaN where unknown. Throws InputError when the
  // grid is empty, the cell is not > 0 or the sizes disagree.
  ElevationMap(const MapGrid& grid, std::vector<float> heights_m, const ElevationMapParams& params = {});

  std::optional<double> Cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                             double max_range_m) const override;
  void CastBatch(std::span<const Ray> rays, double max_range_m, std::span<float> ranges_m_out,
                 int threads) const override;
  std::vector<double> GroundHeights(double x_m, double y_m) const override;
  MapBounds Bounds() const override;
  std::string Kind() const override { return "elevation"; }
  bool TopSurfaceOnly() const override { return true; }

  // Same model without the pyramid, cell by cell; tests compare the two.
  std::optional<double> CastPlain(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                                  double max_range_m) const;

  const MapGrid& grid() const { return grid_; }
  const ElevationMapParams& params() const { return params_; }
  const std::vector<float>& heights_m() const { return heights_m_; }
  float HeightAt(int i, int j) const { return heights_m_[grid_.Index(i, j)]; }
  std::size_t KnownCells() const;
  std::size_t MemoryBytes() const;

 private:
  double CastImpl(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction, double max_range_m,
                  bool use_pyramid) const;

  MapGrid grid_;
  ElevationMapParams params_;
  std::vector<float> heights_m_;
  internal::ZRangePyramid pyramid_;
};

}  // namespace simloc
