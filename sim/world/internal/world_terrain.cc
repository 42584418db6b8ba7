// Terrain generators for the world loader (see world_terrain.h).
#include "sim/world/internal/world_terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace simloc::sim::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

Heightfield MakeGrid(const GridSpec& grid) {
  Heightfield hf;
  hf.cell_m = grid.cell_m;
  hf.origin_x_m = grid.origin_x_m;
  hf.origin_y_m = grid.origin_y_m;
  hf.cols = std::max(2, static_cast<int>(std::lround(grid.size_x_m / grid.cell_m)) + 1);
  hf.rows = std::max(2, static_cast<int>(std::lround(grid.size_y_m / grid.cell_m)) + 1);
  hf.heights_m.assign(static_cast<std::size_t>(hf.cols) * hf.rows, 0.0f);
  return hf;
}

// SplitMix64: a portable, well-mixed hash so the noise is identical on every platform and standard library.
uint64_t Mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Lattice value in [-1, 1].
double LatticeValue(uint64_t seed, int octave, int64_t ix, int64_t iy) {
  uint64_t h = Mix(seed ^ Mix(static_cast<uint64_t>(octave) + 0x51ED270Bull));
  h = Mix(h ^ static_cast<uint64_t>(ix));
  h = Mix(h ^ static_cast<uint64_t>(iy) * 0x632BE59BD9B4E019ull);
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

double Fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }  // C2-continuous blend

double ValueNoise(uint64_t seed, int octave, double u, double v) {
  const double fu = std::floor(u), fv = std::floor(v);
  const auto ix = static_cast<int64_t>(fu), iy = static_cast<int64_t>(fv);
  const double a = Fade(u - fu), b = Fade(v - fv);
  const double v00 = LatticeValue(seed, octave, ix, iy), v10 = LatticeValue(seed, octave, ix + 1, iy);
  const double v01 = LatticeValue(seed, octave, ix, iy + 1), v11 = LatticeValue(seed, octave, ix + 1, iy + 1);
  return (v00 * (1 - a) + v10 * a) * (1 - b) + (v01 * (1 - a) + v11 * a) * b;
}

}  // namespace

Heightfield MakeFlatTerrain(const GridSpec& grid, double height_m) {
  Heightfield hf = MakeGrid(grid);
  std::fill(hf.heights_m.begin(), hf.heights_m.end(), static_cast<float>(height_m));
  return hf;
}

Heightfield GenerateProceduralTerrain(const ProceduralTerrainParams& params) {
  Heightfield hf = MakeGrid(params.grid);
  for (int j = 0; j < hf.rows; ++j) {
    for (int i = 0; i < hf.cols; ++i) {
      const double x = hf.origin_x_m + i * hf.cell_m, y = hf.origin_y_m + j * hf.cell_m;
      double h = 0.0;
      for (std::size_t o = 0; o < params.octaves.size(); ++o) {
        const NoiseOctave& oct = params.octaves[o];
        h += oct.amplitude_m * ValueNoise(params.seed, static_cast<int>(o), x / oct.wavelength_m, y / oct.wavelength_m);
      }
      hf.heights_m[static_cast<std::size_t>(j) * hf.cols + i] = static_cast<float>(h);
    }
  }
  // Scaling about the mean scales every gradient by the same factor, so this meets the limit exactly.
  const double max_slope = MaxSlopeDeg(hf);
  const double limit = std::clamp(params.max_slope_deg, 0.0, 89.0);
  double scale = 1.0;
  if (max_slope > limit && max_slope > 0) scale = std::tan(limit * kPi / 180.0) / std::tan(max_slope * kPi / 180.0);
  const double mean = std::accumulate(hf.heights_m.begin(), hf.heights_m.end(), 0.0) / hf.heights_m.size();
  for (float& h : hf.heights_m) h = static_cast<float>(params.base_height_m + (h - mean) * scale);
  return hf;
}

double MaxSlopeDeg(const Heightfield& t) {
  double max_grad2 = 0.0;
  for (int j = 0; j + 1 < t.rows; ++j) {
    for (int i = 0; i + 1 < t.cols; ++i) {
      const double h00 = t.At(i, j), h10 = t.At(i + 1, j), h01 = t.At(i, j + 1), h11 = t.At(i + 1, j + 1);
      // The two triangles of the (i, j)-(i+1, j+1) diagonal split.
      const double ax = h10 - h00, ay = h11 - h10;
      const double bx = h11 - h01, by = h01 - h00;
      max_grad2 = std::max({max_grad2, ax * ax + ay * ay, bx * bx + by * by});
    }
  }
  return std::atan(std::sqrt(max_grad2) / t.cell_m) * 180.0 / kPi;
}

void FlattenAlongPath(const WorldPath& path, const FlattenParams& params, Heightfield* terrain) {
  const double length = path.LengthM();
  if (path.points_m.size() < 2 || length <= 0) return;
  const bool loop = path.closed && path.points_m.size() > 2;
  const double ds = std::max(0.05, terrain->cell_m * 0.5);
  const int n = std::max(2, static_cast<int>(std::ceil(length / ds)) + (loop ? 0 : 1));
  const double step = loop ? length / n : length / (n - 1);
  std::vector<double> raw(n);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d p = path.PointAt(k * step);
    raw[k] = terrain->HeightAt(p.x(), p.y());
  }
  // Moving average: wraps around for loops, shrinks at the ends of open paths.
  const int half = std::max(0, static_cast<int>(std::lround(params.smooth_m / (2 * step))));
  std::vector<double> profile(n);
  for (int k = 0; k < n; ++k) {
    double sum = 0.0;
    int count = 0;
    for (int d = -half; d <= half; ++d) {
      int m = k + d;
      if (loop) {
        m = ((m % n) + n) % n;
      } else if (m < 0 || m >= n) {
        continue;
      }
      sum += raw[m];
      ++count;
    }
    profile[k] = sum / count;
  }
  // Slope-limit the profile: the mean of the largest limited profile below it (cuts peaks) and the smallest
  // above it (fills hollows) is itself limited and stays closest to the natural ground on both sides.
  const double max_dh = step * std::tan(std::clamp(params.max_slope_deg, 0.0, 89.0) * kPi / 180.0);
  auto envelope = [&](std::vector<double> h, double sign) {
    // sign +1: h[b] <= h[a] + max_dh (from below); sign -1: h[b] >= h[a] - max_dh (from above).
    const int last = loop ? n : n - 1;
    auto relax = [&](int a, int b) {
      if (sign * (h[b] - h[a]) > max_dh + 1e-12) {
        h[b] = h[a] + sign * max_dh;
        return true;
      }
      return false;
    };
    for (int round = 0; round < 16; ++round) {  // a decrease travels at most once around: a few rounds suffice
      bool changed = false;
      for (int k = 1; k <= last; ++k) changed = relax(k - 1, k % n) || changed;
      for (int k = last; k >= 1; --k) changed = relax(k % n, k - 1) || changed;
      if (!changed) break;
    }
    return h;
  };
  const std::vector<double> below = envelope(profile, 1.0), above = envelope(profile, -1.0);
  for (int k = 0; k < n; ++k) profile[k] = 0.5 * (below[k] + above[k]);
  // The target height at a point is a weighted mean of the profile samples around it, with weights falling
  // off with the extra distance beyond the nearest sample. Across a straight path that barely changes with
  // the offset (no cross slope), and unlike "height of the nearest path point" it stays continuous where the
  // nearest point jumps (inside corners, between neighbouring paths).
  std::vector<Eigen::Vector2d> centres(n);
  for (int k = 0; k < n; ++k) centres[k] = path.PointAt(k * step);
  const double sigma = std::max(1.5, 2 * step);  // metres of extra distance per e-fold of weight
  const double cutoff = 12.0 * sigma;
  const double flat_half = 0.5 * path.width_m + params.margin_m;
  const double reach = flat_half + params.blend_m;
  Eigen::AlignedBox2d bounds;
  for (const Eigen::Vector2d& p : path.points_m) bounds.extend(p);
  const double bucket = std::max(2.0, sigma);
  const Eigen::Vector2d b0 = bounds.min().array() - (reach + cutoff + bucket);
  const int bnx = static_cast<int>(std::ceil((bounds.sizes().x() + 2 * (reach + cutoff + bucket)) / bucket)) + 1;
  const int bny = static_cast<int>(std::ceil((bounds.sizes().y() + 2 * (reach + cutoff + bucket)) / bucket)) + 1;
  std::vector<std::vector<int>> buckets(static_cast<std::size_t>(bnx) * bny);
  auto bucket_of = [&](const Eigen::Vector2d& p, int* bx, int* by) {
    *bx = std::clamp(static_cast<int>((p.x() - b0.x()) / bucket), 0, bnx - 1);
    *by = std::clamp(static_cast<int>((p.y() - b0.y()) / bucket), 0, bny - 1);
  };
  for (int k = 0; k < n; ++k) {
    int bx, by;
    bucket_of(centres[k], &bx, &by);
    buckets[static_cast<std::size_t>(by) * bnx + bx].push_back(k);
  }
  const int i0 = std::max(0, static_cast<int>(std::floor((bounds.min().x() - reach - terrain->origin_x_m) / terrain->cell_m)));
  const int i1 = std::min(terrain->cols - 1, static_cast<int>(std::ceil((bounds.max().x() + reach - terrain->origin_x_m) / terrain->cell_m)));
  const int j0 = std::max(0, static_cast<int>(std::floor((bounds.min().y() - reach - terrain->origin_y_m) / terrain->cell_m)));
  const int j1 = std::min(terrain->rows - 1, static_cast<int>(std::ceil((bounds.max().y() + reach - terrain->origin_y_m) / terrain->cell_m)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const Eigen::Vector2d p(terrain->origin_x_m + i * terrain->cell_m, terrain->origin_y_m + j * terrain->cell_m);
      const double d = path.DistanceM(p);
      if (d >= reach) continue;
      // Samples within sqrt(d_nearest^2 + cutoff^2): gather the nearest first, then weight.
      const double radius = d + step + cutoff;
      int bx0, by0, bx1, by1;
      bucket_of(p - Eigen::Vector2d::Constant(radius), &bx0, &by0);
      bucket_of(p + Eigen::Vector2d::Constant(radius), &bx1, &by1);
      double r_min = std::numeric_limits<double>::infinity();
      for (int by = by0; by <= by1; ++by)
        for (int bx = bx0; bx <= bx1; ++bx)
          for (int k : buckets[static_cast<std::size_t>(by) * bnx + bx]) r_min = std::min(r_min, (centres[k] - p).norm());
      double sum_w = 0.0, sum_h = 0.0;
      for (int by = by0; by <= by1; ++by) {
        for (int bx = bx0; bx <= bx1; ++bx) {
          for (int k : buckets[static_cast<std::size_t>(by) * bnx + bx]) {
            const double e = (centres[k] - p).norm() - r_min;
            if (e > cutoff) continue;
            const double wk = std::exp(-e / sigma);
            sum_w += wk;
            sum_h += wk * profile[k];
          }
        }
      }
      if (!(sum_w > 0)) continue;
      double w = 1.0;
      if (d > flat_half) {
        const double t = (d - flat_half) / std::max(1e-9, params.blend_m);
        w = 1.0 - t * t * (3.0 - 2.0 * t);
      }
      float& h = terrain->heights_m[static_cast<std::size_t>(j) * terrain->cols + i];
      h = static_cast<float>(w * (sum_h / sum_w) + (1.0 - w) * h);
    }
  }
}

}  // namespace simloc::sim::internal
