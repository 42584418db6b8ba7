// Truncated 3-D distance field of a map's surfaces (see distance_field.h).
#include "localizer/map/distance_field.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "localizer/common/input_error.h"
#include "localizer/map/elevation_map.h"
#include "localizer/map/mls_map.h"

namespace simloc {

void DistanceFieldParams::ValidateOrThrow() const {
  if (!(resolution_m >= 0.01 && resolution_m <= 10.0))
    throw InputError("", 0, "resolution_m", "must be in [0.01, 10] m");
  if (!(truncation_m >= resolution_m) || !(truncation_m <= 250 * resolution_m))
    throw InputError("", 0, "truncation_m", "must be in [resolution_m, 250 * resolution_m]");
  if (!(max_voxels >= 1.0) || !std::isfinite(max_voxels)) throw InputError("", 0, "max_voxels", "must be >= 1");
}

namespace {

// One line of the squared distance transform (Felzenszwalb & Huttenlocher 2012, "Distance transforms of sampled
// functions"): d[q] = min_p (q - p)^2 + f[p], the lower envelope of parabolas rooted at (p, f[p]). v, z: work
// space of n and n + 1 entries.
void SquaredDistance1d(const double* f, int n, double* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  // z[0] = -inf ends the pop loop at k = 0 at the latest (s is finite).
  auto intersect = [&](int q, int p) {
    return ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
  };
  for (int q = 1; q < n; ++q) {
    double s = intersect(q, v[k]);
    while (s <= z[k]) s = intersect(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

// The transform along one axis of a volume of squared distances (in voxels^2, capped at cap): lines of length n,
// `lines` of them, element e of line l at base(l) + e * stride.
template <typename Base>
void TransformAxis(std::vector<uint16_t>& volume, int n, std::size_t lines, std::size_t stride, Base base,
                   uint16_t cap, int threads) {
#pragma omp parallel num_threads(threads)
  {
    std::vector<double> f(n), d(n), z(n + 1);
    std::vector<int> v(n);
#pragma omp for schedule(static)
    for (std::size_t l = 0; l < lines; ++l) {
      const std::size_t b = base(l);
      bool any = false;
      for (int e = 0; e < n; ++e) {
        f[e] = volume[b + e * stride];
        any |= f[e] < cap;
      }
      if (!any) continue;  // nothing within the cap on this line: it stays capped
      SquaredDistance1d(f.data(), n, d.data(), v.data(), z.data());
      for (int e = 0; e < n; ++e) volume[b + e * stride] = static_cast<uint16_t>(std::min<double>(d[e], cap));
    }
  }
}

}  // namespace

DistanceField DistanceField::FromOccupancy(const Eigen::Vector3d& origin_m, int nx, int ny, int nz,
                                           double resolution_m, double truncation_m,
                                           const std::vector<uint8_t>& occupied, int threads) {
  if (nx <= 0 || ny <= 0 || nz <= 0) throw std::invalid_argument("DistanceField: every dimension must be > 0");
  const std::size_t n = static_cast<std::size_t>(nx) * ny * nz;
  if (occupied.size() != n) throw std::invalid_argument("DistanceField: one occupancy flag per voxel");
  if (!(resolution_m > 0) || !(truncation_m >= resolution_m) || truncation_m > 250 * resolution_m)
    throw std::invalid_argument("DistanceField: need resolution > 0 and truncation in [resolution, 250 resolution]");
  if (threads <= 0) threads = omp_get_max_threads();
  DistanceField field;
  field.origin_m_ = origin_m;
  for (int a = 0; a < 3; ++a) field.origin_f_[a] = static_cast<float>(origin_m[a]);
  field.nx_ = nx;
  field.ny_ = ny;
  field.nz_ = nz;
  field.nx_f_ = static_cast<float>(nx);
  field.ny_f_ = static_cast<float>(ny);
  field.nz_f_ = static_cast<float>(nz);
  field.resolution_m_ = resolution_m;
  field.truncation_m_ = truncation_m;
  field.inv_resolution_ = static_cast<float>(1.0 / resolution_m);

  // Squared distances in voxels^2, capped just above the truncation: below the cap the separable passes are
  // exact (a capped term is >= the cap, so it never wins a minimum that lies below it).
  // (A free voxel's distance is the centres' distance less half a voxel, so the cap is half a voxel farther.)
  const int t_vox = static_cast<int>(std::ceil(truncation_m / resolution_m + 0.5));
  const auto cap = static_cast<uint16_t>(t_vox * t_vox + 1);
  // Two transforms: free voxels get the distance to the nearest occupied one, occupied voxels the distance to
  // the nearest free one (so an endpoint deep inside a building or the ground scores as far from the surface
  // as it is, instead of as on it).
  const std::size_t sx = 1, sy = nx, sz = static_cast<std::size_t>(nx) * ny;
  auto transform = [&](std::vector<uint16_t>& sq) {
    TransformAxis(sq, nx, static_cast<std::size_t>(ny) * nz, sx, [&](std::size_t l) { return l * sy; }, cap, threads);
    TransformAxis(sq, ny, static_cast<std::size_t>(nx) * nz, sy,
                  [&](std::size_t l) { return (l / nx) * sz + (l % nx); }, cap, threads);
    TransformAxis(sq, nz, static_cast<std::size_t>(nx) * ny, sz, [&](std::size_t l) { return l; }, cap, threads);
  };
  std::vector<uint16_t> sq(n), sq_inside(n);
  for (std::size_t c = 0; c < n; ++c) {
    sq[c] = occupied[c] ? 0 : cap;
    sq_inside[c] = occupied[c] ? cap : 0;
  }
  transform(sq);
  transform(sq_inside);
  for (std::size_t c = 0; c < n; ++c)
    if (occupied[c]) sq[c] = sq_inside[c];
  sq_inside = {};

  // 256 codes: code = round(255 * distance / truncation), 255 at and beyond the truncation. The distance of a
  // voxel is from its centre to the nearest face between an occupied and a free voxel: the centres' distance
  // minus half a voxel (exact along an axis), so both voxels at a face read half a voxel, and endpoints on a
  // face score the same on either side of it (0 inside and a whole voxel outside would pull a pose half a
  // voxel into the surfaces). Squared distances
  // are integers below the cap, so a table over them does the sqrt once per value.
  std::vector<uint8_t> code_of(cap + 1);
  for (int s = 0; s <= cap; ++s) {
    const double d_m = s == 0 ? 0.0 : (std::sqrt(static_cast<double>(s)) - 0.5) * resolution_m;  // s > 0 always
    code_of[s] = d_m >= truncation_m ? 255 : static_cast<uint8_t>(std::lround(255.0 * d_m / truncation_m));
  }
  field.codes_.resize(n);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t c = 0; c < n; ++c) field.codes_[c] = code_of[sq[c]];
  return field;
}

DistanceField DistanceField::FromMap(const Map& map, const DistanceFieldParams& params, int threads) {
  params.ValidateOrThrow();
  const double r = params.resolution_m;
  const auto* mls = dynamic_cast<const MlsMap*>(&map);
  const auto* elevation = dynamic_cast<const ElevationMap*>(&map);
  if (!mls && !elevation)
    throw InputError("", 0, "map", "a distance field needs an MLS or an elevation map, not '" + map.Kind() + "'");
  const MapGrid& grid = mls ? mls->grid() : elevation->grid();
  // The occupied intervals of cell (i, j), as (bottom, top); an elevation column reaches down to -inf.
  auto for_each_interval = [&](int i, int j, auto&& use) {
    if (mls) {
      for (const MlsPatch& patch : mls->Patches(i, j)) use(static_cast<double>(patch.bottom_m()), static_cast<double>(patch.z_m));
    } else {
      const float h = elevation->HeightAt(i, j);
      if (std::isfinite(h)) use(-std::numeric_limits<double>::infinity(), static_cast<double>(h));
    }
  };
  double min_top = std::numeric_limits<double>::infinity(), max_top = -min_top;
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.cols; ++i)
      for_each_interval(i, j, [&](double, double top) {
        min_top = std::min(min_top, top);
        max_top = std::max(max_top, top);
      });
  if (!(min_top <= max_top)) throw InputError("", 0, "map", "the map has no surface to build a distance field of");
  // z: from two voxels under the lowest surface (deeper solid is cut there) to the truncation above the highest.
  const Eigen::Vector3d origin(grid.origin_x_m, grid.origin_y_m, min_top - 2 * r);
  const int nx = std::max(1, static_cast<int>(std::ceil(grid.cols * grid.cell_m / r)));
  const int ny = std::max(1, static_cast<int>(std::ceil(grid.rows * grid.cell_m / r)));
  const int nz = std::max(1, static_cast<int>(std::ceil((max_top + params.truncation_m - origin.z()) / r)) + 1);
  const double voxels = static_cast<double>(nx) * ny * nz;
  if (voxels > params.max_voxels)
    throw InputError("", 0, "max_voxels",
                     "the distance field would have " + std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                         std::to_string(nz) + " voxels, above max_voxels " + std::to_string(params.max_voxels) +
                         ": use a coarser resolution_m");
  std::vector<uint8_t> occupied(static_cast<std::size_t>(voxels), 0);
  auto voxel_index = [&](double v, double lo, int count) {
    return std::clamp(static_cast<int>(std::floor((v - lo) / r)), 0, count - 1);
  };
  for (int j = 0; j < grid.rows; ++j) {
    // The voxel columns the cell overlaps (a cell may be larger or smaller than a voxel).
    const double y0 = grid.origin_y_m + j * grid.cell_m;
    const int j0 = voxel_index(y0, origin.y(), ny), j1 = voxel_index(y0 + grid.cell_m * (1 - 1e-9), origin.y(), ny);
    for (int i = 0; i < grid.cols; ++i) {
      const double x0 = grid.origin_x_m + i * grid.cell_m;
      const int i0 = voxel_index(x0, origin.x(), nx), i1 = voxel_index(x0 + grid.cell_m * (1 - 1e-9), origin.x(), nx);
      for_each_interval(i, j, [&](double bottom, double top) {
        const int k0 = voxel_index(std::max(bottom, origin.z()), origin.z(), nz);
        const int k1 = voxel_index(top, origin.z(), nz);
        for (int k = k0; k <= k1; ++k)
          for (int vj = j0; vj <= j1; ++vj)
            for (int vi = i0; vi <= i1; ++vi)
              occupied[(static_cast<std::size_t>(k) * ny + vj) * nx + vi] = 1;
      });
    }
  }
  return FromOccupancy(origin, nx, ny, nz, r, params.truncation_m, occupied, threads);
}

}  // namespace simloc
