// Map builders: aerial survey -> ElevationMap, geometry probes -> MlsMap, points -> MlsMap (see map_builder.h).
#include "sim/mapping/map_builder.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "localizer/common/input_error.h"

namespace simloc::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
// Uniform in (0, 1) from (seed, stream, index): a counter-based generator, independent of evaluation order.
double HashUniform(uint64_t seed, uint64_t stream, uint64_t index) {
  const uint64_t h = SplitMix64(SplitMix64(seed ^ SplitMix64(stream)) ^ index);
  return (static_cast<double>(h >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}
double HashGaussian(uint64_t seed, uint64_t stream, uint64_t index) {
  const double u1 = HashUniform(seed, stream, 2 * index), u2 = HashUniform(seed, stream, 2 * index + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}
constexpr uint64_t kStreamHeightNoise = 1, kStreamThinMiss = 2;

int ResolveThreads(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }

// Which parts of the ground plane any shape's bounding box covers, on a fine raster with every box grown by one
// raster cell. Probes outside it see only the terrain, whose exact surface Heightfield::HeightAt gives without a
// ray cast; on campus that skips most of the probes.
class ShapeCoverage {
 public:
  ShapeCoverage(const WorldDescription& world, double resolution_m) : res_m_(resolution_m) {
    const Eigen::AlignedBox3d box = world.Bounds();
    x0_ = box.min().x() - 2 * res_m_;
    y0_ = box.min().y() - 2 * res_m_;
    cols_ = static_cast<int>(std::ceil((box.max().x() + 2 * res_m_ - x0_) / res_m_)) + 1;
    rows_ = static_cast<int>(std::ceil((box.max().y() + 2 * res_m_ - y0_) / res_m_)) + 1;
    covered_.assign(static_cast<std::size_t>(cols_) * rows_, 0);
    for (const Shape& shape : world.shapes) {
      const Eigen::AlignedBox3d b = ShapeBounds(shape);
      const int i0 = std::max(0, static_cast<int>(std::floor((b.min().x() - x0_) / res_m_)) - 1);
      const int j0 = std::max(0, static_cast<int>(std::floor((b.min().y() - y0_) / res_m_)) - 1);
      const int i1 = std::min(cols_ - 1, static_cast<int>(std::floor((b.max().x() - x0_) / res_m_)) + 1);
      const int j1 = std::min(rows_ - 1, static_cast<int>(std::floor((b.max().y() - y0_) / res_m_)) + 1);
      for (int j = j0; j <= j1; ++j)
        std::fill(covered_.begin() + static_cast<std::ptrdiff_t>(j) * cols_ + i0,
                  covered_.begin() + static_cast<std::ptrdiff_t>(j) * cols_ + i1 + 1, 1);
    }
  }
  bool Covered(double x_m, double y_m) const {
    const double fi = std::floor((x_m - x0_) / res_m_), fj = std::floor((y_m - y0_) / res_m_);
    if (!(fi >= 0 && fj >= 0 && fi < cols_ && fj < rows_)) return false;
    return covered_[static_cast<std::size_t>(fj) * cols_ + static_cast<std::size_t>(fi)] != 0;
  }

 private:
  double res_m_, x0_ = 0, y0_ = 0;
  int cols_ = 0, rows_ = 0;
  std::vector<uint8_t> covered_;
};

// The terrain height under (x, y), or nullopt outside the heightfield.
std::optional<double> TerrainHeight(const Heightfield& terrain, double x_m, double y_m) {
  if (terrain.cols < 2 || terrain.rows < 2) return std::nullopt;
  if (x_m < terrain.origin_x_m || x_m > terrain.max_x_m() || y_m < terrain.origin_y_m || y_m > terrain.max_y_m())
    return std::nullopt;
  return terrain.HeightAt(x_m, y_m);
}

// Separable Gaussian blur of the known cells (sigma in cells, kernel to 3 sigma); unknown cells stay unknown
// and do not contribute.
std::vector<float> SmoothHeights(const MapGrid& grid, const std::vector<float>& heights, double sigma_cells) {
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_cells)));
  std::vector<double> kernel(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k) kernel[k + radius] = std::exp(-0.5 * k * k / (sigma_cells * sigma_cells));
  auto pass = [&](const std::vector<float>& in, bool along_x) {
    std::vector<float> out(in.size(), std::numeric_limits<float>::quiet_NaN());
    for (int j = 0; j < grid.rows; ++j)
      for (int i = 0; i < grid.cols; ++i) {
        const std::size_t c = static_cast<std::size_t>(j) * grid.cols + i;
        if (std::isnan(in[c])) continue;
        double sum = 0, weight = 0;
        for (int k = -radius; k <= radius; ++k) {
          const int ii = along_x ? i + k : i, jj = along_x ? j : j + k;
          if (ii < 0 || jj < 0 || ii >= grid.cols || jj >= grid.rows) continue;
          const float h = in[static_cast<std::size_t>(jj) * grid.cols + ii];
          if (std::isnan(h)) continue;
          sum += kernel[k + radius] * h;
          weight += kernel[k + radius];
        }
        out[c] = static_cast<float>(sum / weight);
      }
    return out;
  };
  return pass(pass(heights, true), false);
}

[[noreturn]] void Bad(const std::string& key, const std::string& reason) {
  throw InputError("<map builder>", 0, key, reason);
}

}  // namespace

MapGrid GridCoveringWorld(const WorldDescription& world, double cell_m) {
  if (!(cell_m > 0) || !std::isfinite(cell_m)) Bad("cell_m", "cell size must be > 0, got " + std::to_string(cell_m));
  const Eigen::AlignedBox3d box = world.Bounds();
  if (box.isEmpty()) Bad("world", "the world is empty");
  MapGrid grid;
  grid.cell_m = cell_m;
  grid.origin_x_m = box.min().x();
  grid.origin_y_m = box.min().y();
  // A hair of tolerance so that 195 m / 0.1 m gives 1950 cells, not 1951.
  const double cols = std::ceil((box.max().x() - box.min().x()) / cell_m - 1e-6);
  const double rows = std::ceil((box.max().y() - box.min().y()) / cell_m - 1e-6);
  if (cols * rows > 4e8) Bad("cell_m", "cell size " + std::to_string(cell_m) + " m gives too many cells");
  grid.cols = std::max(1, static_cast<int>(cols));
  grid.rows = std::max(1, static_cast<int>(rows));
  return grid;
}

AerialSurveyParams AerialSurveyParams::Exact(double cell_m) {
  AerialSurveyParams p;
  p.cell_m = cell_m;
  p.height_noise_sigma_m = 0.0;
  p.edge_smoothing_sigma_m = 0.0;
  p.offset_x_m = p.offset_y_m = 0.0;
  p.miss_thin_probability = 0.0;
  return p;
}

void AerialSurveyParams::Validate() const {
  if (!(cell_m > 0) || !std::isfinite(cell_m)) Bad("cell_m", "cell size must be > 0");
  if (samples_per_axis < 1 || samples_per_axis > 16) Bad("samples_per_axis", "must be in 1..16");
  if (!(height_noise_sigma_m >= 0)) Bad("height_noise_sigma_m", "must be >= 0");
  if (!(edge_smoothing_sigma_m >= 0) || !std::isfinite(edge_smoothing_sigma_m))
    Bad("edge_smoothing_sigma_m", "must be a finite number >= 0");
  if (!std::isfinite(offset_x_m) || !std::isfinite(offset_y_m)) Bad("offset", "must be finite");
  if (!(miss_thin_probability >= 0 && miss_thin_probability <= 1)) Bad("miss_thin_probability", "must be in [0, 1]");
  if (!(thin_max_width_m >= 0)) Bad("thin_max_width_m", "must be >= 0");
}

void GeometryMlsParams::Validate() const {
  if (!(cell_m > 0) || !std::isfinite(cell_m)) Bad("cell_m", "cell size must be > 0");
  if (samples_per_axis < 1 || samples_per_axis > 15) Bad("samples_per_axis", "must be in 1..15");
  if (!(terrain_depth_m >= 0)) Bad("terrain_depth_m", "must be >= 0");
  if (face_samples_per_axis != 0 && (face_samples_per_axis < 2 || face_samples_per_axis > 64))
    Bad("face_samples_per_axis", "must be 0 (no face boxes) or in 2..64");
  if (!(map.gap_threshold_m >= 0) || !(map.clearance_m >= 0) || !(map.max_ground_depth_m >= 0))
    Bad("map", "MLS thresholds must be >= 0");
}

ElevationMap BuildAerialElevationMap(const WorldRaycaster& caster, const AerialSurveyParams& params, int threads) {
  params.Validate();
  const WorldDescription& world = caster.world();
  const MapGrid grid = GridCoveringWorld(world, params.cell_m);
  const Eigen::AlignedBox3d box = world.Bounds();
  const double z_top = box.max().z() + 1.0, range = box.max().z() - box.min().z() + 2.0;

  // Thin shapes the survey misses, decided once per shape.
  std::vector<uint8_t> missed(world.shapes.size(), 0);
  bool any_missed = false;
  for (std::size_t s = 0; s < world.shapes.size(); ++s) {
    const Eigen::AlignedBox3d b = ShapeBounds(world.shapes[s]);
    const bool thin = b.sizes().x() < params.thin_max_width_m && b.sizes().y() < params.thin_max_width_m;
    if (thin && HashUniform(params.seed, kStreamThinMiss, s) < params.miss_thin_probability) {
      missed[s] = 1;
      any_missed = true;
    }
  }

  const ShapeCoverage coverage(world, 0.05);
  std::vector<float> heights(grid.NumCells(), std::numeric_limits<float>::quiet_NaN());
  const int n = params.samples_per_axis;
  const long num_cells = static_cast<long>(grid.NumCells());
#pragma omp parallel for schedule(dynamic, 64) num_threads(ResolveThreads(threads))
  for (long c = 0; c < num_cells; ++c) {
    const int i = static_cast<int>(c % grid.cols), j = static_cast<int>(c / grid.cols);
    double best = -kInf;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const double x = grid.origin_x_m + (i + (a + 0.5) / n) * grid.cell_m - params.offset_x_m;
        const double y = grid.origin_y_m + (j + (b + 0.5) / n) * grid.cell_m - params.offset_y_m;
        if (!coverage.Covered(x, y)) {
          if (const auto h = TerrainHeight(world.terrain, x, y)) best = std::max(best, *h);
          continue;
        }
        const Eigen::Vector3d o(x, y, z_top), d(0, 0, -1);
        if (!any_missed) {
          if (const auto hit = caster.CastFirst(o, d, range)) best = std::max(best, z_top - hit->range_m);
          continue;
        }
        for (const RayCrossing& crossing : caster.CastAll(o, d, range)) {
          if (crossing.shape >= 0 && missed[crossing.shape]) continue;
          best = std::max(best, z_top - crossing.range_m);
          break;
        }
      }
    if (best > -kInf) heights[c] = static_cast<float>(best);
  }
  if (params.edge_smoothing_sigma_m > 0) heights = SmoothHeights(grid, heights, params.edge_smoothing_sigma_m / grid.cell_m);
  if (params.height_noise_sigma_m > 0)
    for (long c = 0; c < num_cells; ++c)
      if (!std::isnan(heights[c]))
        heights[c] += static_cast<float>(params.height_noise_sigma_m * HashGaussian(params.seed, kStreamHeightNoise, c));
  return ElevationMap(grid, std::move(heights));
}

std::vector<ZInterval> VerticalIntervals(const WorldRaycaster& caster, double x_m, double y_m, double z_top_m,
                                         double z_bottom_m, double terrain_depth_m) {
  std::vector<ZInterval> intervals;
  const auto crossings = caster.CastAll({x_m, y_m, z_top_m}, {0, 0, -1}, z_top_m - z_bottom_m);
  int inside = 0;
  double top = 0;
  for (const RayCrossing& c : crossings) {
    const double z = z_top_m - c.range_m;
    if (c.shape < 0) {
      if (!c.entering) continue;  // the underside of the terrain is never seen
      if (inside > 0) intervals.push_back({z, top});
      intervals.push_back({z - terrain_depth_m, z});
      return intervals;
    }
    if (c.entering) {
      if (inside++ == 0) top = z;
    } else if (inside > 0 && --inside == 0) {
      intervals.push_back({z, top});
    }
  }
  if (inside > 0) intervals.push_back({z_bottom_m, top});
  return intervals;
}

namespace {

// A shape the majority vote could lose: narrower than 2 cells across in some horizontal direction (a pole, a
// chair post, a window mullion). Such a shape covers the majority of no cell when it sits on a cell corner, so it
// keeps the old any-probe rule: a cell is solid where any of its probes is inside it.
bool HorizontallyThin(const Shape& shape, double thin_width_m) {
  switch (shape.kind) {
    case ShapeKind::kCylinder:
    case ShapeKind::kCapsule:
    case ShapeKind::kSphere:
      return 2 * shape.radius_m < thin_width_m;
    case ShapeKind::kBox:
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d axis = shape.T_world_shape.linear().col(k);
        if (std::abs(axis.z()) < 0.7 && 2 * shape.half_extents_m[k] < thin_width_m) return true;
      }
      return false;
  }
  return false;
}

// What one vertical probe crosses: the solids of voted (thick) shapes, of thin shapes, and the terrain height
// (NaN when the probe misses the terrain). Each list is a union of disjoint intervals, ascending.
struct ProbeColumn {
  std::vector<ZInterval> thick, thin;
  double terrain_m = std::numeric_limits<double>::quiet_NaN();
};

void UniteIntervals(std::vector<ZInterval>& v) {
  if (v.size() < 2) return;
  std::sort(v.begin(), v.end(), [](const ZInterval& a, const ZInterval& b) { return a.bottom_m < b.bottom_m; });
  std::size_t out = 0;
  for (std::size_t k = 1; k < v.size(); ++k) {
    if (v[k].bottom_m <= v[out].top_m) v[out].top_m = std::max(v[out].top_m, v[k].top_m);
    else v[++out] = v[k];
  }
  v.resize(out + 1);
}

// Every primitive is convex, so a vertical probe enters and leaves each shape at most once: the crossings give
// one interval per shape. A shape still open at the terrain ends there (the part under the terrain is never
// seen); one still open at the bottom of the probe reaches z_bottom_m.
void ProbeShapes(const WorldRaycaster& caster, const std::vector<uint8_t>& thin, double x_m, double y_m,
                 double z_top_m, double z_bottom_m, ProbeColumn& out) {
  out.thick.clear();
  out.thin.clear();
  out.terrain_m = std::numeric_limits<double>::quiet_NaN();
  const auto crossings = caster.CastAll({x_m, y_m, z_top_m}, {0, 0, -1}, z_top_m - z_bottom_m);
  std::vector<std::pair<int, double>> open;  // shape, z where the probe entered it
  double floor_m = z_bottom_m;
  for (const RayCrossing& c : crossings) {
    const double z = z_top_m - c.range_m;
    if (c.shape < 0) {
      if (!c.entering) continue;  // the underside of the terrain is never seen
      out.terrain_m = z;
      floor_m = z;
      break;
    }
    if (c.entering) {
      open.push_back({c.shape, z});
      continue;
    }
    const auto it = std::find_if(open.begin(), open.end(), [&](const auto& o) { return o.first == c.shape; });
    if (it == open.end()) continue;
    (thin[c.shape] ? out.thin : out.thick).push_back({z, it->second});
    open.erase(it);
  }
  for (const auto& [shape, top] : open) (thin[shape] ? out.thin : out.thick).push_back({floor_m, top});
  UniteIntervals(out.thick);
  UniteIntervals(out.thin);
}

// The cell's solid intervals from its probes (sub-cell centres): a height is solid where more than half of the
// probes are inside a thick shape or under the terrain (so a vertical face lies at the cell border nearest to
// it, unbiased, instead of a whole cell out), plus every thin shape's interval of any probe. The terrain counts
// as solid from below; the merged interval that reaches down there is cut to [min terrain - depth, ...].
void VoteCell(const std::vector<const ProbeColumn*>& probes, double terrain_depth_m, double z_floor_m,
              std::vector<std::pair<double, int>>& events, std::vector<ZInterval>& out) {
  out.clear();
  events.clear();
  double min_terrain = kInf;
  for (const ProbeColumn* p : probes) {
    double below = -kInf;  // the terrain column's top, merged with the solids that touch it
    if (!std::isnan(p->terrain_m)) {
      below = p->terrain_m;
      min_terrain = std::min(min_terrain, p->terrain_m);
    }
    for (const ZInterval& iv : p->thick) {
      if (below > -kInf && iv.bottom_m <= below) {
        below = std::max(below, iv.top_m);
        continue;
      }
      events.push_back({iv.bottom_m, +1});
      events.push_back({iv.top_m, -1});
    }
    if (below > -kInf) {
      events.push_back({z_floor_m, +1});
      events.push_back({below, -1});
    }
    out.insert(out.end(), p->thin.begin(), p->thin.end());
  }
  // Ascending; at equal heights the ends before the starts, so a solid needs a majority over a positive extent.
  std::sort(events.begin(), events.end());
  const int need = static_cast<int>(probes.size()) / 2 + 1;
  int count = 0;
  double start = 0;
  for (const auto& [z, delta] : events) {
    const int before = count;
    count += delta;
    if (before < need && count >= need) start = z;
    if (before >= need && count < need && z > start) {
      ZInterval iv{start, z};
      if (start <= z_floor_m && min_terrain < kInf) iv.bottom_m = std::min(z, min_terrain) - terrain_depth_m;
      out.push_back(iv);
    }
  }
}

// Top of the probe's lowest solid run: the terrain and every shape interval that touches it from above (or, with
// no terrain, the shapes reaching down to the probe's bottom); -inf when the probe has none.
double LowestRunTop(const ProbeColumn& p, double z_floor_m, std::vector<ZInterval>& scratch) {
  scratch.assign(p.thick.begin(), p.thick.end());
  scratch.insert(scratch.end(), p.thin.begin(), p.thin.end());
  std::sort(scratch.begin(), scratch.end(), [](const ZInterval& a, const ZInterval& b) { return a.bottom_m < b.bottom_m; });
  double top = std::isnan(p.terrain_m) ? -kInf : p.terrain_m;
  for (const ZInterval& iv : scratch) {
    if ((top == -kInf && iv.bottom_m <= z_floor_m + 1e-6) || iv.bottom_m <= top + 1e-6) top = std::max(top, iv.top_m);
    else if (top > -kInf) break;
  }
  return top;
}

// The solid probes of a face box must agree on their intervals above the ground within this.
constexpr double kPrismToleranceM = 0.02;

// Whether a shape stands above the height ground_m at this probe (by more than 1 mm).
bool ShapeBetween(const ProbeColumn& p, double ground_m, double cap_m) {
  for (const auto* list : {&p.thick, &p.thin})
    for (const ZInterval& iv : *list)
      if (iv.top_m > ground_m + 1e-3 && iv.bottom_m < cap_m - 1e-3) return true;
  return false;
}

// The probe's shape solids between ground_m and cap_m, clipped to them and united.
void ShapesBetween(const ProbeColumn& p, double ground_m, double cap_m, std::vector<ZInterval>& out) {
  out.clear();
  for (const auto* list : {&p.thick, &p.thin})
    for (const ZInterval& iv : *list)
      if (iv.top_m > ground_m + 1e-3 && iv.bottom_m < cap_m - 1e-3)
        out.push_back({std::max(iv.bottom_m, ground_m), std::min(iv.top_m, cap_m)});
  UniteIntervals(out);
}

// a = a intersected with b (both ascending, disjoint).
void IntersectIntervals(std::vector<ZInterval>& a, const std::vector<ZInterval>& b, std::vector<ZInterval>& scratch) {
  scratch.clear();
  std::size_t i = 0, k = 0;
  while (i < a.size() && k < b.size()) {
    const double lo = std::max(a[i].bottom_m, b[k].bottom_m), hi = std::min(a[i].top_m, b[k].top_m);
    if (lo < hi) scratch.push_back({lo, hi});
    if (a[i].top_m < b[k].top_m) ++i;
    else ++k;
  }
  a.swap(scratch);
}

// The lowest bottom of a shape solid that hangs over the ground (an overhang: a ceiling, a canopy, a desk top).
double LowestOverhang(const ProbeColumn& p, double ground_m) {
  double lowest = kInf;
  for (const auto* list : {&p.thick, &p.thin})
    for (const ZInterval& iv : *list)
      if (iv.bottom_m > ground_m + 1e-3) lowest = std::min(lowest, iv.bottom_m);
  return lowest;
}

}  // namespace

MlsMap BuildMlsFromGeometry(const WorldRaycaster& caster, const GeometryMlsParams& params, int threads) {
  params.Validate();
  const WorldDescription& world = caster.world();
  const MapGrid grid = GridCoveringWorld(world, params.cell_m);
  const Eigen::AlignedBox3d box = world.Bounds();
  const double z_top = box.max().z() + 1.0, z_bottom = box.min().z() - 1.0;
  const int num_threads = ResolveThreads(threads);

  std::vector<uint8_t> thin(world.shapes.size(), 0);
  for (std::size_t s = 0; s < world.shapes.size(); ++s)
    thin[s] = HorizontallyThin(world.shapes[s], 2 * grid.cell_m) ? 1 : 0;

  // n x n probes per cell at the sub-cell centres (i + (a + 0.5) / n) * cell.
  const int n = params.samples_per_axis;
  const double spacing = grid.cell_m / n;
  const ShapeCoverage coverage(world, spacing);
  auto probe_at = [&](double x, double y, ProbeColumn& out) {
    if (coverage.Covered(x, y)) {
      ProbeShapes(caster, thin, x, y, z_top, z_bottom, out);
    } else {
      out.thick.clear();
      out.thin.clear();
      out.terrain_m = TerrainHeight(world.terrain, x, y).value_or(std::numeric_limits<double>::quiet_NaN());
    }
  };
  auto probe = [&](int a, int b, ProbeColumn& out) {
    probe_at(grid.origin_x_m + (a + 0.5) * spacing, grid.origin_y_m + (b + 0.5) * spacing, out);
  };
  const int m = params.face_samples_per_axis;

  // One parallel loop over chunks of cell rows (a parallel region per row spins idle threads).
  constexpr int kChunkRows = 8;
  const int num_chunks = (grid.rows + kChunkRows - 1) / kChunkRows;
  struct Chunk {
    std::vector<uint32_t> counts;
    std::vector<MlsPatch> patches;
    std::vector<MlsFaceBox> face_boxes;
  };
  std::vector<Chunk> chunks(num_chunks);
  const int probe_cols = grid.cols * n;
#pragma omp parallel for schedule(dynamic, 1) num_threads(num_threads)
  for (int chunk = 0; chunk < num_chunks; ++chunk) {
    Chunk& out = chunks[chunk];
    const int j_begin = chunk * kChunkRows, j_end = std::min(grid.rows, j_begin + kChunkRows);
    // The probe rows of the chunk's cell rows and, for the face boxes, of the cell rows next to them.
    const int jb_lo = m > 0 ? std::max(0, j_begin - 1) : j_begin, jb_hi = m > 0 ? std::min(grid.rows, j_end + 1) : j_end;
    std::vector<std::vector<ProbeColumn>> band((jb_hi - jb_lo) * n, std::vector<ProbeColumn>(probe_cols));
    std::vector<const ProbeColumn*> cell_probes(n * n);
    std::vector<std::pair<double, int>> events;
    std::vector<ZInterval> intervals, scratch;
    std::vector<ProbeColumn> fine(m > 0 ? m * m : 0);
    std::vector<uint8_t> fine_solid(fine.size());
    std::vector<std::vector<ZInterval>> fine_above(fine.size());
    std::vector<ZInterval> common, mine_set;
    for (int jb = jb_lo; jb < jb_hi; ++jb)
      for (int r = 0; r < n; ++r)
        for (int a = 0; a < probe_cols; ++a) probe(a, jb * n + r, band[(jb - jb_lo) * n + r][a]);
    for (int j = j_begin; j < j_end; ++j) {
      const std::vector<ProbeColumn>* rows = &band[(j - jb_lo) * n];
      for (int i = 0; i < grid.cols; ++i) {
        for (int r = 0; r < n; ++r)
          for (int a = 0; a < n; ++a) cell_probes[r * n + a] = &rows[r][i * n + a];
        VoteCell(cell_probes, params.terrain_depth_m, z_bottom, events, intervals);
        std::optional<MlsFaceBox> face;
        if (m > 0) {
          // A face cell: the probes of this cell and its 8 neighbours disagree on whether a shape stands above
          // their lowest ground.
          double ground = kInf;
          const int i_lo = std::max(0, i - 1) * n, i_hi = std::min(grid.cols, i + 2) * n;
          const int r_lo = (std::max(jb_lo, j - 1) - jb_lo) * n, r_hi = (std::min(jb_hi, j + 2) - jb_lo) * n;
          for (int r = r_lo; r < r_hi; ++r)
            for (int a = i_lo; a < i_hi; ++a) ground = std::min(ground, LowestRunTop(band[r][a], z_bottom, scratch));
          // Under something every probe has over it (a ceiling, a canopy over a trunk) the face ends where the
          // lowest overhang begins: from there up the cell is whole (z_top). Only with face_boxes_under_overhangs;
          // else such cells have a shape above the ground at every probe and get no box (builder v5's default).
          double cap = kInf;
          {
            bool first_probe = true;
            double lowest_overhang = kInf;
            for (int r = r_lo; r < r_hi; ++r)
              for (int a = i_lo; a < i_hi; ++a) {
                ShapesBetween(band[r][a], ground, kInf, first_probe ? common : mine_set);
                if (!first_probe) IntersectIntervals(common, mine_set, scratch);
                first_probe = false;
                lowest_overhang = std::min(lowest_overhang, LowestOverhang(band[r][a], ground));
              }
            if (params.face_boxes_under_overhangs && !common.empty()) cap = std::min(common.front().bottom_m, lowest_overhang);
          }
          bool any = false, all = true;
          for (int r = r_lo; r < r_hi; ++r)
            for (int a = i_lo; a < i_hi; ++a) {
              const bool above = ShapeBetween(band[r][a], ground, cap);
              any = any || above;
              all = all && above;
            }
          if (any && !all) {
            const double fs = grid.cell_m / m;
            const double cx = grid.origin_x_m + i * grid.cell_m, cy = grid.origin_y_m + j * grid.cell_m;
            int a0 = m, a1 = -1, b0 = m, b1 = -1, solid = 0;
            double z_full = ground;
            for (int b = 0; b < m; ++b)
              for (int a = 0; a < m; ++a) {
                ProbeColumn& f = fine[b * m + a];
                probe_at(cx + (a + 0.5) * fs, cy + (b + 0.5) * fs, f);
                fine_solid[b * m + a] = ShapeBetween(f, ground, cap) ? 1 : 0;
                if (fine_solid[b * m + a]) {
                  ++solid;
                  a0 = std::min(a0, a), a1 = std::max(a1, a), b0 = std::min(b0, b), b1 = std::max(b1, b);
                } else {
                  z_full = std::max(z_full, LowestRunTop(f, z_bottom, scratch));
                }
              }
            // Only prisms get a box: the solid probes must see the same intervals above the ground (a wall, a
            // pole, a trunk). A rounded rim (a canopy) or a sloped edge would come out as a block sticking out, so
            // it keeps the majority vote.
            bool prism = true;
            if (solid > 0 && solid < m * m) {
              std::vector<ZInterval>* first = nullptr;
              for (std::size_t k = 0; k < fine.size() && prism; ++k) {
                if (!fine_solid[k]) continue;
                std::vector<ZInterval>& mine = fine_above[k];
                ShapesBetween(fine[k], ground, cap, mine);
                if (!first) {
                  first = &mine;
                  continue;
                }
                if (mine.size() != first->size()) prism = false;
                for (std::size_t v = 0; prism && v < mine.size(); ++v)
                  prism = std::abs(mine[v].top_m - (*first)[v].top_m) <= kPrismToleranceM &&
                          std::abs(mine[v].bottom_m - (*first)[v].bottom_m) <= kPrismToleranceM;
              }
            }
            if (prism && solid > 0 && solid < m * m) {
              for (std::size_t k = 0; k < fine.size(); ++k)
                if (fine_solid[k]) {
                  intervals.insert(intervals.end(), fine[k].thick.begin(), fine[k].thick.end());
                  intervals.insert(intervals.end(), fine[k].thin.begin(), fine[k].thin.end());
                }
              // The face between the last solid probe and the first free one: half way (5 mm at most off).
              auto q = [m](int k) { return static_cast<uint8_t>(std::lround(255.0 * k / m)); };
              MlsFaceBox box;
              box.cell = static_cast<uint32_t>(grid.Index(i, j));
              box.x0 = q(a0), box.x1 = q(a1 + 1), box.y0 = q(b0), box.y1 = q(b1 + 1);
              box.z_full_m = static_cast<float>(std::clamp(std::min(z_full, cap), -0.5 * kMaxMapAbsHeightM, 0.5 * kMaxMapAbsHeightM));
              box.z_top_m = static_cast<float>(std::clamp(cap, double(box.z_full_m), 0.5 * kMaxMapAbsHeightM));
              face = box;
            }
          }
        }
        const auto cell = PatchesFromIntervals(intervals, params.map.gap_threshold_m);
        if (face && !cell.empty()) out.face_boxes.push_back(*face);
        out.counts.push_back(static_cast<uint32_t>(cell.size()));
        out.patches.insert(out.patches.end(), cell.begin(), cell.end());
      }
    }
  }

  std::vector<uint32_t> offsets;
  offsets.reserve(grid.NumCells() + 1);
  offsets.push_back(0);
  std::size_t total = 0;
  for (const Chunk& c : chunks) total += c.patches.size();
  std::vector<MlsPatch> patches;
  patches.reserve(total);
  std::vector<MlsFaceBox> face_boxes;
  for (Chunk& c : chunks) {
    for (uint32_t k : c.counts) offsets.push_back(offsets.back() + k);
    patches.insert(patches.end(), c.patches.begin(), c.patches.end());
    face_boxes.insert(face_boxes.end(), c.face_boxes.begin(), c.face_boxes.end());
    c = Chunk{};
  }
  return MlsMap(grid, params.map, std::move(offsets), std::move(patches), std::move(face_boxes));
}

MlsMap BuildMlsFromPoints(const std::vector<Eigen::Vector3f>& points, const PointsMlsParams& params) {
  MapGrid grid;
  if (params.grid) {
    grid = *params.grid;
  } else {
    if (!(params.cell_m > 0) || !std::isfinite(params.cell_m)) Bad("cell_m", "cell size must be > 0");
    if (points.empty()) Bad("points", "no points to build a map from");
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
    for (const auto& p : points) {
      if (!p.allFinite()) continue;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    if (!(lo.x() <= hi.x())) Bad("points", "no finite points");
    grid.cell_m = params.cell_m;
    grid.origin_x_m = std::floor(lo.x() / params.cell_m) * params.cell_m;
    grid.origin_y_m = std::floor(lo.y() / params.cell_m) * params.cell_m;
    grid.cols = static_cast<int>(std::floor((hi.x() - grid.origin_x_m) / params.cell_m)) + 1;
    grid.rows = static_cast<int>(std::floor((hi.y() - grid.origin_y_m) / params.cell_m)) + 1;
    if (double(grid.cols) * grid.rows > 4e8) Bad("cell_m", "the points span too many cells");
  }
  // Counting sort of the points into cells.
  std::vector<uint32_t> cell_of(points.size(), UINT32_MAX);
  std::vector<uint32_t> start(grid.NumCells() + 1, 0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k].allFinite()) continue;
    const auto cell = grid.CellOf(points[k].x(), points[k].y());
    if (!cell) continue;
    cell_of[k] = static_cast<uint32_t>(grid.Index(cell->first, cell->second));
    ++start[cell_of[k] + 1];
  }
  for (std::size_t c = 0; c < grid.NumCells(); ++c) start[c + 1] += start[c];
  std::vector<float> z_sorted(start.back());
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < points.size(); ++k)
    if (cell_of[k] != UINT32_MAX) z_sorted[fill[cell_of[k]]++] = points[k].z();

  std::vector<uint32_t> offsets{0};
  offsets.reserve(grid.NumCells() + 1);
  std::vector<MlsPatch> patches;
  std::vector<ZInterval> intervals;
  for (std::size_t c = 0; c < grid.NumCells(); ++c) {
    intervals.clear();
    for (uint32_t k = start[c]; k < start[c + 1]; ++k) intervals.push_back({z_sorted[k], z_sorted[k]});
    const auto cell = PatchesFromIntervals(intervals, params.map.gap_threshold_m);
    patches.insert(patches.end(), cell.begin(), cell.end());
    offsets.push_back(static_cast<uint32_t>(patches.size()));
  }
  return MlsMap(grid, params.map, std::move(offsets), std::move(patches));
}


}  // namespace simloc::sim
