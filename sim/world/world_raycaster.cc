// WorldRaycaster: exact analytic ray casts against the world's primitives and triangulated heightfield.
// Shapes sit in a uniform 2-D grid over their xy bounds, the terrain is walked cell by cell (2-D DDA) below a
// per-block min/max height, so a ray only tests what lies near its path. No mutable state: thread-safe.
#include "sim/world/world_raycaster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace simloc::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTinyDir = 1e-12;       // direction components below this count as zero
constexpr double kBaryEps = 1e-10;       // triangle edges are closed, so rays along shared edges still hit
constexpr int kTerrainBlockCells = 8;    // cells per side of a min/max block
constexpr int kMaxGridCellsPerAxis = 512;

// Entry and exit of a ray through a convex solid, with the outward normals there (shape frame).
struct Interval {
  double t_in = kInf;
  double t_out = -kInf;
  Eigen::Vector3d n_in = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_out = Eigen::Vector3d::Zero();
  bool Valid() const { return t_in <= t_out; }
  // The first surface ahead of the ray's origin: the entry, or the exit for an origin inside the solid; false
  // when the whole interval lies behind the origin.
  bool FirstAhead(double* t, Eigen::Vector3d* n) const {
    if (t_in >= 0) {
      *t = t_in;
      *n = n_in;
    } else if (t_out >= 0) {
      *t = t_out;
      *n = n_out;
    } else {
      return false;
    }
    return true;
  }
};

bool BoxInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h, Interval* out) {
  Interval iv;
  iv.t_in = -kInf;
  iv.t_out = kInf;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < kTinyDir) {
      if (std::abs(o[a]) > h[a]) return false;
      continue;
    }
    const double inv = 1.0 / d[a];
    double t0 = (-h[a] - o[a]) * inv, t1 = (h[a] - o[a]) * inv;
    double s0 = -1.0, s1 = 1.0;  // outward normal sign at the -h face and at the +h face
    if (t0 > t1) {
      std::swap(t0, t1);
      std::swap(s0, s1);
    }
    if (t0 > iv.t_in) {
      iv.t_in = t0;
      iv.n_in = Eigen::Vector3d::Zero();
      iv.n_in[a] = s0;
    }
    if (t1 < iv.t_out) {
      iv.t_out = t1;
      iv.n_out = Eigen::Vector3d::Zero();
      iv.n_out[a] = s1;
    }
    if (iv.t_in > iv.t_out) return false;
  }
  *out = iv;
  return true;
}

bool SphereInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, Interval* out) {
  const double b = o.dot(d);
  const double c = o.squaredNorm() - r * r;
  const double disc = b * b - c;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  out->t_in = -b - s;
  out->t_out = -b + s;
  out->n_in = (o + out->t_in * d) / r;
  out->n_out = (o + out->t_out * d) / r;
  return true;
}

// Infinite cylinder about local z clipped to |z| <= hh; `caps` says whether the z planes are surfaces.
bool CylinderInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double hh, bool caps, Interval* out) {
  Interval iv;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a < kTinyDir * kTinyDir) {
    if (o.x() * o.x() + o.y() * o.y() > r * r) return false;
    iv.t_in = -kInf;
    iv.t_out = kInf;
  } else {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - a * c;
    if (disc < 0) return false;
    const double s = std::sqrt(disc);
    iv.t_in = (-b - s) / a;
    iv.t_out = (-b + s) / a;
    const Eigen::Vector3d pi = o + iv.t_in * d, po = o + iv.t_out * d;
    iv.n_in = Eigen::Vector3d(pi.x(), pi.y(), 0) / r;
    iv.n_out = Eigen::Vector3d(po.x(), po.y(), 0) / r;
  }
  if (std::abs(d.z()) < kTinyDir) {
    if (std::abs(o.z()) > hh) return false;
  } else {
    double t0 = (-hh - o.z()) / d.z(), t1 = (hh - o.z()) / d.z();
    double s0 = -1.0, s1 = 1.0;
    if (t0 > t1) {
      std::swap(t0, t1);
      std::swap(s0, s1);
    }
    if (t0 > iv.t_in) {
      iv.t_in = t0;
      iv.n_in = Eigen::Vector3d(0, 0, caps ? s0 : 0);
    }
    if (t1 < iv.t_out) {
      iv.t_out = t1;
      iv.n_out = Eigen::Vector3d(0, 0, caps ? s1 : 0);
    }
  }
  if (!iv.Valid()) return false;
  *out = iv;
  return true;
}

// A capsule is convex, so its interval is the union of its straight part's and its end spheres' intervals.
bool CapsuleInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double hh, Interval* out) {
  Interval result;
  bool any = false;
  auto merge = [&](const Interval& iv) {
    if (iv.t_in < result.t_in) {
      result.t_in = iv.t_in;
      result.n_in = iv.n_in;
    }
    if (iv.t_out > result.t_out) {
      result.t_out = iv.t_out;
      result.n_out = iv.n_out;
    }
    any = true;
  };
  // Spheres first so that at equal range (the rim where parts meet) the sphere's normal wins.
  for (double zc : {hh, -hh}) {
    Interval iv;
    const Eigen::Vector3d oc = o - Eigen::Vector3d(0, 0, zc);
    if (SphereInterval(oc, d, r, &iv)) merge(iv);
  }
  Interval iv;
  if (CylinderInterval(o, d, r, hh, false, &iv)) {
    // Entering through the cut planes is inside a sphere, already covered above.
    if (iv.n_in.z() != 0 || iv.n_in.squaredNorm() == 0) iv.t_in = kInf;
    if (iv.n_out.z() != 0 || iv.n_out.squaredNorm() == 0) iv.t_out = -kInf;
    if (iv.t_in < kInf || iv.t_out > -kInf) merge(iv);
  }
  if (!any || !result.Valid()) return false;
  *out = result;
  return true;
}

// Walks the cells of a 2-D grid that the ray's xy projection crosses for t in [t0, t1]; visit(ix, iy,
// t_enter, t_exit) returns false to stop.
template <typename Visit>
void WalkGrid(double gx0, double gy0, double cell, int nx, int ny, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
              double t0, double t1, Visit&& visit) {
  if (!(t1 >= t0)) return;
  const double px = o.x() + d.x() * t0, py = o.y() + d.y() * t0;
  int ix = std::clamp(static_cast<int>(std::floor((px - gx0) / cell)), 0, nx - 1);
  int iy = std::clamp(static_cast<int>(std::floor((py - gy0) / cell)), 0, ny - 1);
  int sx = 0, sy = 0;
  double next_x = kInf, next_y = kInf, dtx = kInf, dty = kInf;
  if (d.x() > kTinyDir) {
    sx = 1;
    dtx = cell / d.x();
    next_x = (gx0 + (ix + 1) * cell - o.x()) / d.x();
  } else if (d.x() < -kTinyDir) {
    sx = -1;
    dtx = -cell / d.x();
    next_x = (gx0 + ix * cell - o.x()) / d.x();
  }
  if (d.y() > kTinyDir) {
    sy = 1;
    dty = cell / d.y();
    next_y = (gy0 + (iy + 1) * cell - o.y()) / d.y();
  } else if (d.y() < -kTinyDir) {
    sy = -1;
    dty = -cell / d.y();
    next_y = (gy0 + iy * cell - o.y()) / d.y();
  }
  double t_enter = t0;
  while (true) {
    const double t_exit = std::max(t_enter, std::min({next_x, next_y, t1}));
    if (!visit(ix, iy, t_enter, t_exit)) return;
    if (t_exit >= t1) return;
    if (next_x < next_y) {
      ix += sx;
      t_enter = t_exit;
      next_x += dtx;
    } else {
      iy += sy;
      t_enter = t_exit;
      next_y += dty;
    }
    if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) return;
  }
}

// Clips the ray to an axis-aligned box; returns false when it misses within [t0, t1].
bool ClipToBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
               double* t0, double* t1) {
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < kTinyDir) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    *t0 = std::max(*t0, ta);
    *t1 = std::min(*t1, tb);
    if (*t0 > *t1) return false;
  }
  return true;
}

// Ray-triangle (Moeller-Trumbore), two-sided; returns the range or a negative value on a miss.
double RayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return -1.0;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) * inv;
  if (u < -kBaryEps || u > 1 + kBaryEps) return -1.0;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < -kBaryEps || u + v > 1 + kBaryEps) return -1.0;
  return e2.dot(q) * inv;
}

struct TerrainHit {
  double t;
  Eigen::Vector3d normal_up;  // unit, z > 0
};

}  // namespace

struct WorldRaycaster::Impl {
  struct Prim {
    ShapeKind kind;
    Eigen::Matrix3d R_shape_world;  // rotates world vectors into the shape frame
    Eigen::Matrix3d R_world_shape;
    Eigen::Vector3d p_world;  // shape origin
    Eigen::Vector3d half;
    double radius;
    double half_height;
    Eigen::Vector3d lo, hi;  // world-frame bounds, a cheap reject before the exact test
  };

  // Shapes.
  std::vector<Prim> prims;
  bool has_shapes = false;
  double gx0 = 0, gy0 = 0, gcell = 1;
  int gnx = 1, gny = 1;
  double gzmin = 0, gzmax = 0;
  std::vector<int> cell_start;  // CSR: items of cell c are cell_items[cell_start[c] .. cell_start[c+1])
  std::vector<int> cell_items;
  std::vector<float> cell_zmin, cell_zmax;

  // Terrain.
  const Heightfield* hf = nullptr;
  bool has_terrain = false;
  int tnx = 0, tny = 0;  // cells
  int bnx = 0, bny = 0;  // blocks
  std::vector<float> block_zmin, block_zmax;
  double tzmin = 0, tzmax = 0;

  void Build(const WorldDescription& world) {
    BuildShapes(world);
    BuildTerrain(world.terrain);
  }

  void BuildShapes(const WorldDescription& world) {
    prims.reserve(world.shapes.size());
    Eigen::AlignedBox3d all;
    all.setEmpty();
    std::vector<Eigen::AlignedBox3d> bounds;
    for (const Shape& s : world.shapes) {
      Prim p;
      p.kind = s.kind;
      p.R_world_shape = s.T_world_shape.linear();
      p.R_shape_world = p.R_world_shape.transpose();
      p.p_world = s.T_world_shape.translation();
      p.half = s.half_extents_m;
      p.radius = s.radius_m;
      p.half_height = s.half_height_m;
      bounds.push_back(ShapeBounds(s));
      p.lo = bounds.back().min();
      p.hi = bounds.back().max();
      prims.push_back(p);
      all.extend(bounds.back());
    }
    has_shapes = !prims.empty();
    if (!has_shapes) return;
    // Pad so that crossings at the very edge of a shape's bounds still fall into one of its cells.
    constexpr double kPad = 1e-6;
    const Eigen::Vector3d lo = all.min().array() - 1e-3, hi = all.max().array() + 1e-3;
    gzmin = lo.z();
    gzmax = hi.z();
    const double area = (hi.x() - lo.x()) * (hi.y() - lo.y());
    gcell = std::max(std::sqrt(area / static_cast<double>(prims.size())) * 0.7, 0.25);
    gcell = std::max({gcell, (hi.x() - lo.x()) / kMaxGridCellsPerAxis, (hi.y() - lo.y()) / kMaxGridCellsPerAxis});
    gx0 = lo.x();
    gy0 = lo.y();
    gnx = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / gcell)));
    gny = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / gcell)));
    const std::size_t ncells = static_cast<std::size_t>(gnx) * gny;
    std::vector<int> counts(ncells + 1, 0);
    auto cell_range = [&](const Eigen::AlignedBox3d& b, int* ix0, int* ix1, int* iy0, int* iy1) {
      *ix0 = std::clamp(static_cast<int>(std::floor((b.min().x() - kPad - gx0) / gcell)), 0, gnx - 1);
      *ix1 = std::clamp(static_cast<int>(std::floor((b.max().x() + kPad - gx0) / gcell)), 0, gnx - 1);
      *iy0 = std::clamp(static_cast<int>(std::floor((b.min().y() - kPad - gy0) / gcell)), 0, gny - 1);
      *iy1 = std::clamp(static_cast<int>(std::floor((b.max().y() + kPad - gy0) / gcell)), 0, gny - 1);
    };
    for (const auto& b : bounds) {
      int ix0, ix1, iy0, iy1;
      cell_range(b, &ix0, &ix1, &iy0, &iy1);
      for (int iy = iy0; iy <= iy1; ++iy)
        for (int ix = ix0; ix <= ix1; ++ix) ++counts[static_cast<std::size_t>(iy) * gnx + ix + 1];
    }
    for (std::size_t c = 0; c < ncells; ++c) counts[c + 1] += counts[c];
    cell_start = counts;
    cell_items.resize(cell_start.back());
    cell_zmin.assign(ncells, std::numeric_limits<float>::max());
    cell_zmax.assign(ncells, std::numeric_limits<float>::lowest());
    std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t k = 0; k < bounds.size(); ++k) {
      int ix0, ix1, iy0, iy1;
      cell_range(bounds[k], &ix0, &ix1, &iy0, &iy1);
      for (int iy = iy0; iy <= iy1; ++iy) {
        for (int ix = ix0; ix <= ix1; ++ix) {
          const std::size_t c = static_cast<std::size_t>(iy) * gnx + ix;
          cell_items[fill[c]++] = static_cast<int>(k);
          cell_zmin[c] = std::min(cell_zmin[c], static_cast<float>(std::nextafter(bounds[k].min().z(), -kInf)));
          cell_zmax[c] = std::max(cell_zmax[c], static_cast<float>(std::nextafter(bounds[k].max().z(), kInf)));
        }
      }
    }
    // float rounding must not shrink the ranges.
    for (std::size_t c = 0; c < ncells; ++c) {
      cell_zmin[c] = std::nextafter(cell_zmin[c], std::numeric_limits<float>::lowest());
      cell_zmax[c] = std::nextafter(cell_zmax[c], std::numeric_limits<float>::max());
    }
  }

  void BuildTerrain(const Heightfield& terrain) {
    hf = &terrain;
    has_terrain = terrain.cols >= 2 && terrain.rows >= 2 &&
                  terrain.heights_m.size() == static_cast<std::size_t>(terrain.cols) * terrain.rows;
    if (!has_terrain) return;
    tnx = terrain.cols - 1;
    tny = terrain.rows - 1;
    bnx = (tnx + kTerrainBlockCells - 1) / kTerrainBlockCells;
    bny = (tny + kTerrainBlockCells - 1) / kTerrainBlockCells;
    block_zmin.assign(static_cast<std::size_t>(bnx) * bny, std::numeric_limits<float>::max());
    block_zmax.assign(static_cast<std::size_t>(bnx) * bny, std::numeric_limits<float>::lowest());
    tzmin = kInf;
    tzmax = -kInf;
    for (int j = 0; j < terrain.rows; ++j) {
      for (int i = 0; i < terrain.cols; ++i) {
        const float h = terrain.At(i, j);
        tzmin = std::min(tzmin, static_cast<double>(h));
        tzmax = std::max(tzmax, static_cast<double>(h));
        // A sample on a block border belongs to the blocks on both sides.
        for (int bj = std::max(0, (j - 1) / kTerrainBlockCells); bj <= std::min(bny - 1, j / kTerrainBlockCells); ++bj) {
          for (int bi = std::max(0, (i - 1) / kTerrainBlockCells); bi <= std::min(bnx - 1, i / kTerrainBlockCells); ++bi) {
            const std::size_t b = static_cast<std::size_t>(bj) * bnx + bi;
            block_zmin[b] = std::min(block_zmin[b], h);
            block_zmax[b] = std::max(block_zmax[b], h);
          }
        }
      }
    }
  }

  // Whether the ray can meet shape k's bounds within [0, t_limit]; inv_d = 1 / d per component. Branch-free
  // slabs: a NaN from 0 * inf loses every min/max below, which only makes the test more permissive.
  bool MayHit(int k, const Eigen::Vector3d& o, const Eigen::Vector3d& inv_d, double t_limit) const {
    const Prim& p = prims[k];
    double t0 = 0.0, t1 = t_limit;
    for (int a = 0; a < 3; ++a) {
      const double ta = (p.lo[a] - o[a]) * inv_d[a], tb = (p.hi[a] - o[a]) * inv_d[a];
      t0 = std::max(t0, std::min(ta, tb));
      t1 = std::min(t1, std::max(ta, tb));
    }
    return t0 <= t1;
  }

  bool ShapeInterval(int k, const Eigen::Vector3d& o_world, const Eigen::Vector3d& d_world, Interval* iv) const {
    const Prim& p = prims[k];
    const Eigen::Vector3d o = p.R_shape_world * (o_world - p.p_world);
    const Eigen::Vector3d d = p.R_shape_world * d_world;
    bool hit = false;
    switch (p.kind) {
      case ShapeKind::kBox: hit = BoxInterval(o, d, p.half, iv); break;
      case ShapeKind::kSphere: hit = SphereInterval(o, d, p.radius, iv); break;
      case ShapeKind::kCylinder: hit = CylinderInterval(o, d, p.radius, p.half_height, true, iv); break;
      case ShapeKind::kCapsule: hit = CapsuleInterval(o, d, p.radius, p.half_height, iv); break;
    }
    if (!hit) return false;
    iv->n_in = p.R_world_shape * iv->n_in;
    iv->n_out = p.R_world_shape * iv->n_out;
    return true;
  }

  static bool ZOverlap(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double ta, double tb, double zmin, double zmax) {
    const double za = o.z() + d.z() * ta, zb = o.z() + d.z() * tb;
    return std::max(za, zb) >= zmin && std::min(za, zb) <= zmax;
  }

  // Walks the shape grid over [0, t_max]; visit(shape_index, t_enter, t_exit) per candidate in each cell;
  // the visitor returns the (possibly shrunk) t_max to continue with.
  template <typename Visit>
  void WalkShapes(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, Visit&& visit) const {
    if (!has_shapes) return;
    double t0 = 0.0, t1 = t_max;
    if (!ClipToBox(o, d, {gx0, gy0, gzmin}, {gx0 + gnx * gcell, gy0 + gny * gcell, gzmax}, &t0, &t1)) return;
    WalkGrid(gx0, gy0, gcell, gnx, gny, o, d, t0, t1, [&](int ix, int iy, double te, double tx) {
      const std::size_t c = static_cast<std::size_t>(iy) * gnx + ix;
      if (cell_start[c] == cell_start[c + 1]) return true;
      if (!ZOverlap(o, d, te, tx, cell_zmin[c], cell_zmax[c])) return true;
      for (int k = cell_start[c]; k < cell_start[c + 1]; ++k) visit(cell_items[k]);
      return visit.Continue(tx);
    });
  }

  // Terrain crossings in [0, t_max]; visit(hit) returns false to stop (the hits of one cell come together,
  // cells in ray order).
  template <typename Visit>
  void WalkTerrain(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, Visit&& visit) const {
    if (!has_terrain) return;
    double t0 = 0.0, t1 = t_max;
    const double cell = hf->cell_m;
    const Eigen::Vector3d lo(hf->origin_x_m, hf->origin_y_m, tzmin), hi(hf->max_x_m(), hf->max_y_m(), tzmax);
    if (!ClipToBox(o, d, lo, hi, &t0, &t1)) return;
    const double block = cell * kTerrainBlockCells;
    bool stop = false;
    WalkGrid(hf->origin_x_m, hf->origin_y_m, block, bnx, bny, o, d, t0, t1, [&](int bi, int bj, double bte, double btx) {
      const std::size_t b = static_cast<std::size_t>(bj) * bnx + bi;
      if (!ZOverlap(o, d, bte, btx, block_zmin[b], block_zmax[b])) return true;
      WalkGrid(hf->origin_x_m, hf->origin_y_m, cell, tnx, tny, o, d, bte, btx, [&](int i, int j, double te, double tx) {
        const double h00 = hf->At(i, j), h10 = hf->At(i + 1, j), h01 = hf->At(i, j + 1), h11 = hf->At(i + 1, j + 1);
        if (!ZOverlap(o, d, te, tx, std::min({h00, h10, h01, h11}), std::max({h00, h10, h01, h11}))) return true;
        const double x0 = hf->origin_x_m + i * cell, y0 = hf->origin_y_m + j * cell;
        const Eigen::Vector3d p00(x0, y0, h00), p10(x0 + cell, y0, h10), p01(x0, y0 + cell, h01),
            p11(x0 + cell, y0 + cell, h11);
        // Diagonal (i, j)-(i+1, j+1), as documented in world_description.h.
        const double ta = RayTriangle(o, d, p00, p10, p11);
        const double tb = RayTriangle(o, d, p00, p11, p01);
        const bool hit_a = ta >= 0 && ta <= t_max, hit_b = tb >= 0 && tb <= t_max;
        if (!hit_a && !hit_b) return true;
        TerrainHit hits[2];
        int n = 0;
        if (hit_a) hits[n++] = {ta, Eigen::Vector3d(h00 - h10, h10 - h11, cell).normalized()};
        if (hit_b) hits[n++] = {tb, Eigen::Vector3d(h01 - h11, h00 - h01, cell).normalized()};
        if (n == 2 && hits[1].t < hits[0].t) std::swap(hits[0], hits[1]);
        for (int k = 0; k < n && !stop; ++k) stop = !visit(hits[k]);
        return !stop;
      });
      return !stop;
    });
  }
};

WorldRaycaster::WorldRaycaster(const WorldDescription& world) : world_(world), impl_(std::make_unique<Impl>()) {
  impl_->Build(world);
}

WorldRaycaster::~WorldRaycaster() = default;

std::optional<RayHit> WorldRaycaster::CastFirst(const Eigen::Vector3d& origin_world, const Eigen::Vector3d& direction_world,
                                                double max_range_m) const {
  if (!(max_range_m > 0)) return std::nullopt;
  const Eigen::Vector3d& o = origin_world;
  const Eigen::Vector3d& d = direction_world;
  RayHit best;
  best.range_m = kInf;
  impl_->WalkTerrain(o, d, max_range_m, [&](const TerrainHit& h) {
    best.range_m = h.t;
    best.normal_world = h.normal_up;
    best.shape = -1;
    return false;  // the first cell with a hit holds the nearest terrain crossing
  });
  struct Visitor {
    const WorldRaycaster::Impl* impl;
    const Eigen::Vector3d& o;
    const Eigen::Vector3d& d;
    Eigen::Vector3d inv_d;
    double max_range;
    RayHit* best;
    void operator()(int k) const {
      Interval iv;
      if (!impl->MayHit(k, o, inv_d, best->range_m) || !impl->ShapeInterval(k, o, d, &iv)) return;
      double t;
      Eigen::Vector3d n;
      if (!iv.FirstAhead(&t, &n)) return;
      if (t < best->range_m && t <= max_range) {
        best->range_m = t;
        best->normal_world = n;
        best->shape = k;
      }
    }
    bool Continue(double t_exit) const { return best->range_m > t_exit; }
  };
  impl_->WalkShapes(o, d, std::min(max_range_m, best.range_m), Visitor{impl_.get(), o, d, d.cwiseInverse(), max_range_m, &best});
  if (!(best.range_m <= max_range_m)) return std::nullopt;
  if (best.normal_world.dot(d) > 0) best.normal_world = -best.normal_world;
  return best;
}

std::vector<RayCrossing> WorldRaycaster::CastAll(const Eigen::Vector3d& origin_world, const Eigen::Vector3d& direction_world,
                                                 double max_range_m) const {
  std::vector<RayCrossing> out;
  if (!(max_range_m > 0)) return out;
  const Eigen::Vector3d& o = origin_world;
  const Eigen::Vector3d& d = direction_world;
  impl_->WalkTerrain(o, d, max_range_m, [&](const TerrainHit& h) {
    out.push_back({h.t, h.normal_up.dot(d) < 0, -1});
    return true;
  });
  // A hit on an edge shared by two triangles is found by both; keep one.
  std::sort(out.begin(), out.end(), [](const RayCrossing& a, const RayCrossing& b) { return a.range_m < b.range_m; });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const RayCrossing& a, const RayCrossing& b) {
                          return a.entering == b.entering && std::abs(a.range_m - b.range_m) < 1e-9;
                        }),
            out.end());
  const std::size_t terrain_count = out.size();
  struct Visitor {
    const WorldRaycaster::Impl* impl;
    const Eigen::Vector3d& o;
    const Eigen::Vector3d& d;
    Eigen::Vector3d inv_d;
    double max_range;
    std::vector<RayCrossing>* out;
    void operator()(int k) const {
      Interval iv;
      if (!impl->MayHit(k, o, inv_d, max_range) || !impl->ShapeInterval(k, o, d, &iv)) return;
      if (iv.t_in >= 0 && iv.t_in <= max_range) out->push_back({iv.t_in, true, k});
      if (iv.t_out >= 0 && iv.t_out <= max_range) out->push_back({iv.t_out, false, k});
    }
    bool Continue(double) const { return true; }
  };
  impl_->WalkShapes(o, d, max_range_m, Visitor{impl_.get(), o, d, d.cwiseInverse(), max_range_m, &out});
  // Shapes spanning several grid cells were tested once per cell: keep one crossing of each kind per shape.
  auto shape_begin = out.begin() + static_cast<std::ptrdiff_t>(terrain_count);
  std::sort(shape_begin, out.end(), [](const RayCrossing& a, const RayCrossing& b) {
    return a.shape != b.shape ? a.shape < b.shape : a.entering < b.entering;
  });
  out.erase(std::unique(shape_begin, out.end(),
                        [](const RayCrossing& a, const RayCrossing& b) { return a.shape == b.shape && a.entering == b.entering; }),
            out.end());
  std::stable_sort(out.begin(), out.end(), [](const RayCrossing& a, const RayCrossing& b) {
    if (a.range_m != b.range_m) return a.range_m < b.range_m;
    return a.entering > b.entering;  // at a shared point, enter the next solid before leaving the last
  });
  return out;
}

// ---- DynamicShapes ----

struct DynamicShapes::Data {
  struct Prim {
    ShapeKind kind;
    Eigen::Matrix3d R_shape_world;
    Eigen::Matrix3d R_world_shape;
    Eigen::Vector3d p_world;
    Eigen::Vector3d half;
    double radius;
    double half_height;
  };
  struct Group {
    int id = 0;
    Eigen::Vector3d lo, hi;
    std::vector<Prim> prims;
  };
  std::vector<Group> groups;
};

DynamicShapes::DynamicShapes() = default;
DynamicShapes::~DynamicShapes() = default;
DynamicShapes::DynamicShapes(DynamicShapes&&) noexcept = default;
DynamicShapes& DynamicShapes::operator=(DynamicShapes&&) noexcept = default;

DynamicShapes::DynamicShapes(const std::vector<Shape>& shapes, const std::vector<int>& group_of_shape)
    : data_(std::make_unique<Data>()) {
  for (std::size_t k = 0; k < shapes.size() && k < group_of_shape.size(); ++k) {
    const Shape& s = shapes[k];
    const int id = group_of_shape[k];
    auto it = std::find_if(data_->groups.begin(), data_->groups.end(), [&](const Data::Group& g) { return g.id == id; });
    if (it == data_->groups.end()) {
      Data::Group g;
      g.id = id;
      g.lo = Eigen::Vector3d::Constant(kInf);
      g.hi = Eigen::Vector3d::Constant(-kInf);
      data_->groups.push_back(g);
      it = data_->groups.end() - 1;
    }
    const Eigen::AlignedBox3d b = ShapeBounds(s);
    it->lo = it->lo.cwiseMin(b.min() - Eigen::Vector3d::Constant(1e-6));
    it->hi = it->hi.cwiseMax(b.max() + Eigen::Vector3d::Constant(1e-6));
    Data::Prim p;
    p.kind = s.kind;
    p.R_world_shape = s.T_world_shape.linear();
    p.R_shape_world = p.R_world_shape.transpose();
    p.p_world = s.T_world_shape.translation();
    p.half = s.half_extents_m;
    p.radius = s.radius_m;
    p.half_height = s.half_height_m;
    it->prims.push_back(p);
  }
}

bool DynamicShapes::empty() const { return !data_ || data_->groups.empty(); }

std::optional<RayHit> DynamicShapes::CastFirst(const Eigen::Vector3d& o_world, const Eigen::Vector3d& d_world,
                                               double max_range_m) const {
  if (empty() || !(max_range_m > 0)) return std::nullopt;
  RayHit best;
  best.range_m = kInf;
  for (const Data::Group& g : data_->groups) {
    double t0 = 0.0, t1 = std::min(max_range_m, best.range_m);
    if (!ClipToBox(o_world, d_world, g.lo, g.hi, &t0, &t1)) continue;
    for (const Data::Prim& p : g.prims) {
      const Eigen::Vector3d o = p.R_shape_world * (o_world - p.p_world);
      const Eigen::Vector3d d = p.R_shape_world * d_world;
      Interval iv;
      bool hit = false;
      switch (p.kind) {
        case ShapeKind::kBox: hit = BoxInterval(o, d, p.half, &iv); break;
        case ShapeKind::kSphere: hit = SphereInterval(o, d, p.radius, &iv); break;
        case ShapeKind::kCylinder: hit = CylinderInterval(o, d, p.radius, p.half_height, true, &iv); break;
        case ShapeKind::kCapsule: hit = CapsuleInterval(o, d, p.radius, p.half_height, &iv); break;
      }
      if (!hit) continue;
      double t;
      Eigen::Vector3d n;
      if (!iv.FirstAhead(&t, &n)) continue;
      if (t < best.range_m && t <= max_range_m) {
        best.range_m = t;
        best.normal_world = p.R_world_shape * n;
        best.shape = -1;
        best.dynamic_group = g.id;
      }
    }
  }
  if (!(best.range_m <= max_range_m)) return std::nullopt;
  if (best.normal_world.dot(d_world) > 0) best.normal_world = -best.normal_world;
  return best;
}

std::optional<RayHit> WorldRaycaster::CastFirst(const Eigen::Vector3d& origin_world, const Eigen::Vector3d& direction_world,
                                                double max_range_m, const DynamicShapes* dynamic) const {
  if (dynamic == nullptr || dynamic->empty()) return CastFirst(origin_world, direction_world, max_range_m);
  const std::optional<RayHit> moving = dynamic->CastFirst(origin_world, direction_world, max_range_m);
  // The static cast only needs to look as far as the moving hit.
  const std::optional<RayHit> fixed = CastFirst(origin_world, direction_world, moving ? moving->range_m : max_range_m);
  if (fixed && (!moving || fixed->range_m <= moving->range_m)) return fixed;
  return moving;
}

}  // namespace simloc::sim
