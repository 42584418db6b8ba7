// DistanceField: a truncated 3-D Euclidean distance field of a map's surfaces, for the likelihood-field
// (endpoint) measurement model: the distance from any point to the nearest occupied voxel of a voxelisation of
// the map (an MLS map's patch intervals, an elevation map's columns), found by one lookup. Voxels are cubes of
// resolution_m; a free voxel holds the distance from its centre to the nearest occupied voxel's face, an
// occupied voxel the distance to the nearest free voxel's face (unsigned: an endpoint deep inside a building
// is as far from the surface as it is), each the exact distance between voxel centres (Felzenszwalb-
// Huttenlocher's separable squared distance transform along x, then y, then z) minus half a voxel, up to
// truncation_m, stored as 8 bits (truncation_m / 255 per step); farther points, and points outside the
// field's box, read truncation_m. Built once per map in memory
// (the campus at 0.2 m: 975 x 730 x ~100 voxels, one byte each); immutable after construction.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "localizer/map/map.h"

namespace simloc {

struct DistanceFieldParams {
  double resolution_m = 0.2;  // voxel edge
  double truncation_m = 2.0;  // distances are stored up to this; farther reads this (<= 250 voxels)
  // The build refuses fields larger than this (bytes of the stored field; the build needs 3x that briefly).
  double max_voxels = 400e6;
  void ValidateOrThrow() const;  // InputError naming the key
};

class DistanceField {
 public:
  // occupied: nx * ny * nz flags, index (k * ny + j) * nx + i for the voxel whose lower corner is
  // origin_m + resolution_m * (i, j, k). Throws std::invalid_argument on inconsistent sizes.
  static DistanceField FromOccupancy(const Eigen::Vector3d& origin_m, int nx, int ny, int nz, double resolution_m,
                                     double truncation_m, const std::vector<uint8_t>& occupied, int threads = 0);
  // The surfaces of an MlsMap (each patch's interval [bottom, top]) or an ElevationMap (each known cell a column
  // from below the lowest surface up to its height), over the map's x-y bounds and the height range of its
  // surfaces (deep patches are cut a little below the lowest top). Throws InputError for other map kinds, an
  // empty map, or a field above params.max_voxels.
  static DistanceField FromMap(const Map& map, const DistanceFieldParams& params, int threads = 0);

  // The stored code of the voxel containing (x, y, z) [m, world]: 0 = distance 0, 255 = truncation_m or farther,
  // and outside the box.
  uint8_t CodeAt(float x_m, float y_m, float z_m) const {
    const float fi = (x_m - origin_f_[0]) * inv_resolution_, fj = (y_m - origin_f_[1]) * inv_resolution_,
                fk = (z_m - origin_f_[2]) * inv_resolution_;
    // Negative and NaN coordinates fail the >= 0 tests; the casts below are then never reached.
    if (!(fi >= 0.0f && fj >= 0.0f && fk >= 0.0f && fi < nx_f_ && fj < ny_f_ && fk < nz_f_)) return 255;
    const auto i = static_cast<std::size_t>(fi), j = static_cast<std::size_t>(fj), k = static_cast<std::size_t>(fk);
    return codes_[(k * ny_ + j) * nx_ + i];
  }
  double Decode(uint8_t code) const { return code * (truncation_m_ / 255.0); }
  double DistanceAt(const Eigen::Vector3d& p_m) const {
    return Decode(CodeAt(static_cast<float>(p_m.x()), static_cast<float>(p_m.y()), static_cast<float>(p_m.z())));
  }

  const Eigen::Vector3d& origin_m() const { return origin_m_; }
  int nx() const { return static_cast<int>(nx_); }
  int ny() const { return static_cast<int>(ny_); }
  int nz() const { return static_cast<int>(nz_); }
  double resolution_m() const { return resolution_m_; }
  double truncation_m() const { return truncation_m_; }
  std::size_t MemoryBytes() const { return codes_.size(); }

 private:
  Eigen::Vector3d origin_m_ = Eigen::Vector3d::Zero();
  float origin_f_[3] = {0, 0, 0};
  std::size_t nx_ = 0, ny_ = 0, nz_ = 0;
  float nx_f_ = 0, ny_f_ = 0, nz_f_ = 0;
  double resolution_m_ = 1.0, truncation_m_ = 1.0;
  float inv_resolution_ = 1.0f;
  std::vector<uint8_t> codes_;
};

}  // namespace simloc
