// The MLS packet walk (see mls_packet_walk.h). Compiled with -ffp-contract=off (localizer/CMakeLists.txt): with
// AVX-512 the compiler could otherwise fuse a multiply and an add into one FMA, which rounds once instead of
// twice and would give ranges that differ from the scalar walk's in the last bit.
#include "localizer/map/internal/mls_packet_walk.h"

#include <immintrin.h>

#include <bit>
#include <cstddef>
#include <vector>

#include "localizer/map/mls_map.h"

// GCC 12 reports -Wmaybe-uninitialized inside its own AVX-512 intrinsics (the _mm512_undefined_* they start from).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace simloc::internal {

bool PacketWalkUsable(const PacketCastMap& map) {
  static const bool cpu = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  if (!cpu || map.grid == nullptr || map.pyramid == nullptr || map.pyramid->levels.size() > 7) return false;
  const std::size_t slots = map.tiles_x * 16 * (static_cast<std::size_t>(map.grid->rows) / 4 + 1);
  if (slots >= (std::size_t{1} << 31)) return false;
  for (const ZRangePyramid::Level& level : map.pyramid->levels)
    if (level.blocks.size() >= (std::size_t{1} << 31)) return false;
  return true;
}

#define SIMLOC_AVX512 __attribute__((target("avx512f,avx512vl")))

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// std::min(a, b) is (b < a) ? b : a and MINPD(x, y) is x < y ? x : y, so std::min(a, b) == MINPD(b, a), also for
// signed zeros; likewise std::max.
SIMLOC_AVX512 inline __m512d StdMin(__m512d a, __m512d b) { return _mm512_min_pd(b, a); }
SIMLOC_AVX512 inline __m512d StdMax(__m512d a, __m512d b) { return _mm512_max_pd(b, a); }

// LineT of map_grid.h: (origin + k * s - o) * inv.
SIMLOC_AVX512 inline __m512d LineT(__m512d origin, __m256i k, __m512d s, __m512d o, __m512d inv) {
  return _mm512_mul_pd(_mm512_sub_pd(_mm512_add_pd(origin, _mm512_mul_pd(_mm512_cvtepi32_pd(k), s)), o), inv);
}

// ClampedFloor of map_grid.h: v > lo ? v : lo, then v < hi ? v : hi, then truncation.
SIMLOC_AVX512 inline __m256i ClampedFloor(__m512d v, __m256i lo, __m256i hi) {
  v = _mm512_max_pd(v, _mm512_cvtepi32_pd(lo));
  v = _mm512_min_pd(v, _mm512_cvtepi32_pd(hi));
  return _mm512_cvttpd_epi32(v);
}

// The scalar cell test of a multi-patch cell, as MlsMap's walk does it.
inline double MultiPatchHit(const PacketCastMap& m, uint64_t record, double oz, double dz, double inv_dz, double t0,
                            double t1, bool origin_in_cell) {
  const double z0 = oz + dz * t0, z1 = oz + dz * t1;
  const double z_lo = std::min(z0, z1), z_hi = std::max(z0, z1);
  const uint32_t first = static_cast<uint32_t>(record);
  const uint32_t end = first + (static_cast<uint32_t>(record >> 32) & m.count_mask);
  double best = kInf;
  for (uint32_t p = first; p < end; ++p) {
    const double top = m.patches[p].z_m, bottom = top - double(m.patches[p].depth_m);
    best = std::min(best, IntervalHit(oz, dz, inv_dz, bottom, top, t0, t1, z_lo, z_hi, origin_in_cell));
  }
  return best < kInf ? best : -1.0;
}

// Loads, for the lanes of `mask`, the 32-byte pyramid block at each lane's address and transposes them into
// min_bottom, max_top, band_lo, band_hi vectors. Eight loads and twelve shuffles: cheaper here than four gathers,
// which measured about 15 cycles each on this machine. Lanes outside the mask read a dummy block.
alignas(64) const double kDummyBlock[4] = {0.0, 0.0, 0.0, 0.0};
SIMLOC_AVX512 inline void LoadBlocks(__m512i addr, __mmask8 mask, __m512d& min_bottom, __m512d& max_top,
                                     __m512d& band_lo, __m512d& band_hi) {
  addr = _mm512_mask_mov_epi64(_mm512_set1_epi64(static_cast<int64_t>(reinterpret_cast<uintptr_t>(kDummyBlock))), mask, addr);
  alignas(64) int64_t a[8];
  _mm512_store_si512(a, addr);
  auto row = [&a](int l) __attribute__((target("avx512f,avx512vl"), always_inline)) {
    return _mm256_loadu_pd(reinterpret_cast<const double*>(static_cast<uintptr_t>(a[l])));
  };
  const __m512d z0 = _mm512_insertf64x4(_mm512_castpd256_pd512(row(0)), row(2), 1);
  const __m512d z1 = _mm512_insertf64x4(_mm512_castpd256_pd512(row(1)), row(3), 1);
  const __m512d z2 = _mm512_insertf64x4(_mm512_castpd256_pd512(row(4)), row(6), 1);
  const __m512d z3 = _mm512_insertf64x4(_mm512_castpd256_pd512(row(5)), row(7), 1);
  const __m512d t0 = _mm512_unpacklo_pd(z0, z1), t1 = _mm512_unpackhi_pd(z0, z1);
  const __m512d t2 = _mm512_unpacklo_pd(z2, z3), t3 = _mm512_unpackhi_pd(z2, z3);
  min_bottom = _mm512_shuffle_f64x2(t0, t2, 0x88);
  band_lo = _mm512_shuffle_f64x2(t0, t2, 0xdd);
  max_top = _mm512_shuffle_f64x2(t1, t3, 0x88);
  band_hi = _mm512_shuffle_f64x2(t1, t3, 0xdd);
}

// The rays and walk state of eight lanes: level, index at that level and its index box, exit (tx, ty) and, at
// level 0, entry (ex, ey) parameters, the end of the current walk (tend), the block walk's t_cur and the ray
// height there (za); per level l >= 1 the block it descended from and its tend (si, sj, st), to resume it when the walk below finds nothing.
struct Lanes {
  __m512d ox, oy, oz, dx, dy, dz, idx, idy, idz, t_lo, t_hi;
  __m256i sx, sy, xn, yn;
  __m256i L, i, j, ilo, ihi, jlo, jhi;
  __m512d tx, ty, ex, ey, tend, tcur, za;
  __m256i si[8], sj[8];
  __m512d st[8];
  __mmask8 active, setup, wait;  // wait: the lane stays at its multi-patch cell for one step
  __m512i ray_id;
};
constexpr int kPackets = 4;

#define SIMLOC_LANE_REFS(P)                                                                                          \
  [[maybe_unused]] auto &ox = P.ox, &oy = P.oy, &oz = P.oz, &dx = P.dx, &dy = P.dy, &dz = P.dz, &idx = P.idx, &idy = P.idy,       \
       &idz = P.idz, &t_lo = P.t_lo, &t_hi = P.t_hi;                                                              \
  [[maybe_unused]] auto &sx = P.sx, &sy = P.sy, &xn = P.xn, &yn = P.yn, &L = P.L, &i = P.i, &j = P.j, &ilo = P.ilo, &ihi = P.ihi,  \
       &jlo = P.jlo, &jhi = P.jhi;                                                                                \
  [[maybe_unused]] auto &tx = P.tx, &ty = P.ty, &ex = P.ex, &ey = P.ey, &tend = P.tend, &tcur = P.tcur, &za = P.za;               \
  [[maybe_unused]] auto &si = P.si, &sj = P.sj;                                                                                    \
  [[maybe_unused]] auto &st = P.st;                                                                                                \
  [[maybe_unused]] auto &active = P.active, &setup = P.setup, &wait = P.wait;                                                  \
  [[maybe_unused]] auto &ray_id = P.ray_id

// The prepared rays of a call, in the order they enter the lanes (rays that miss the map box are not here).
struct RayQueue {
  std::vector<double> ox, oy, oz, dx, dy, dz, inv_dx, inv_dy, inv_dz, t_lo, t_hi;
  std::vector<int32_t> sx, sy;
  std::vector<int64_t> id;
  long size = 0;
  void Resize(long n) {
    for (auto* v : {&ox, &oy, &oz, &dx, &dy, &dz, &inv_dx, &inv_dy, &inv_dz, &t_lo, &t_hi}) v->resize(n + 8);
    sx.resize(n + 8), sy.resize(n + 8), id.resize(n + 8);
  }
};

// PrepareRay of map_grid.h for eight rays at once, the same operations lane by lane; valid rays are appended to
// the queue, the others get range -1 at once.
SIMLOC_AVX512 void PrepareRays(const MapGrid& g, const Ray* rays, long n, double max_range_m, double z_lo,
                               double z_hi, float* out, RayQueue& q) {
  const __m512d inf = _mm512_set1_pd(kInf), zero = _mm512_setzero_pd();
  const __m512i abs_mask = _mm512_set1_epi64(0x7fffffffffffffffLL);
  auto finite = [&](__m512d v) __attribute__((target("avx512f,avx512vl"), always_inline)) {
    return _mm512_cmp_pd_mask(_mm512_castsi512_pd(_mm512_and_si512(_mm512_castpd_si512(v), abs_mask)), inf, _CMP_LT_OQ);
  };
  const __m512d x_lo = _mm512_set1_pd(g.origin_x_m), x_hi = _mm512_set1_pd(g.max_x_m());
  const __m512d y_lo = _mm512_set1_pd(g.origin_y_m), y_hi = _mm512_set1_pd(g.max_y_m());
  const __m512d zl = _mm512_set1_pd(z_lo), zh = _mm512_set1_pd(z_hi), one = _mm512_set1_pd(1.0);
  const __m256i stride = _mm256_mullo_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(sizeof(Ray) / 4));
  static_assert(sizeof(Ray) % 4 == 0);
  q.size = 0;
  for (long k = 0; k < n; k += 8) {
    const __mmask8 lanes = static_cast<__mmask8>(n - k >= 8 ? 0xff : (1u << (n - k)) - 1);
    const float* base = reinterpret_cast<const float*>(rays + k);
    auto field = [&](int offset_floats) __attribute__((target("avx512f,avx512vl"), always_inline)) {
      return _mm512_cvtps_pd(_mm256_mmask_i32gather_ps(_mm256_setzero_ps(), lanes, stride, base + offset_floats, 4));
    };
    static_assert(offsetof(Ray, origin_m) == 0 && offsetof(Ray, direction) == 12 && offsetof(Ray, max_range_m) == 24);
    const __m512d ox = field(0), oy = field(1), oz = field(2), dx = field(3), dy = field(4), dz = field(5);
    const __m512d range = StdMin(_mm512_set1_pd(max_range_m), field(6));
    __mmask8 valid = lanes & _mm512_cmp_pd_mask(range, zero, _CMP_GT_OQ) & finite(ox) & finite(oy) & finite(oz) &
                     finite(dx) & finite(dy) & finite(dz);
    __m512d t_lo = zero, t_hi = range;
    __m512d inv_dx, inv_dy;
    __m256i sx, sy;
    auto slab = [&](__m512d o, __m512d d, __m512d lo, __m512d hi, __m512d& inv, __m256i& step)
        __attribute__((target("avx512f,avx512vl"), always_inline)) {
      const __mmask8 flat = _mm512_cmp_pd_mask(d, zero, _CMP_EQ_OQ);
      valid &= ~flat | (_mm512_cmp_pd_mask(o, lo, _CMP_GE_OQ) & _mm512_cmp_pd_mask(o, hi, _CMP_LT_OQ));
      inv = _mm512_mask_mov_pd(_mm512_div_pd(one, d), flat, inf);
      const __mmask8 pos = _mm512_cmp_pd_mask(d, zero, _CMP_GT_OQ);
      step = _mm256_mask_mov_epi32(_mm256_mask_mov_epi32(_mm256_set1_epi32(-1), pos, _mm256_set1_epi32(1)), flat,
                                   _mm256_setzero_si256());
      __m512d t0 = _mm512_mul_pd(_mm512_sub_pd(lo, o), inv), t1 = _mm512_mul_pd(_mm512_sub_pd(hi, o), inv);
      const __mmask8 swap = _mm512_cmp_pd_mask(t0, t1, _CMP_GT_OQ);
      const __m512d a = _mm512_mask_mov_pd(t0, swap, t1), b = _mm512_mask_mov_pd(t1, swap, t0);
      t_lo = _mm512_mask_mov_pd(t_lo, ~flat, StdMax(t_lo, a));
      t_hi = _mm512_mask_mov_pd(t_hi, ~flat, StdMin(t_hi, b));
    };
    slab(ox, dx, x_lo, x_hi, inv_dx, sx);
    slab(oy, dy, y_lo, y_hi, inv_dy, sy);
    const __mmask8 flat_z = _mm512_cmp_pd_mask(dz, zero, _CMP_EQ_OQ);
    valid &= ~flat_z | ~(_mm512_cmp_pd_mask(oz, zl, _CMP_LT_OQ) | _mm512_cmp_pd_mask(oz, zh, _CMP_GT_OQ));
    {
      __m512d t0 = _mm512_div_pd(_mm512_sub_pd(zl, oz), dz), t1 = _mm512_div_pd(_mm512_sub_pd(zh, oz), dz);
      const __mmask8 swap = _mm512_cmp_pd_mask(t0, t1, _CMP_GT_OQ);
      const __m512d a = _mm512_mask_mov_pd(t0, swap, t1), b = _mm512_mask_mov_pd(t1, swap, t0);
      const __mmask8 use_a = ~flat_z & (finite(a) | _mm512_cmp_pd_mask(a, zero, _CMP_GT_OQ));
      const __mmask8 use_b = ~flat_z & (finite(b) | _mm512_cmp_pd_mask(b, zero, _CMP_LT_OQ));
      t_lo = _mm512_mask_mov_pd(t_lo, use_a, StdMax(t_lo, a));
      t_hi = _mm512_mask_mov_pd(t_hi, use_b, StdMin(t_hi, b));
    }
    valid &= _mm512_cmp_pd_mask(t_lo, t_hi, _CMP_LE_OQ);
    const __m512d inv_dz = _mm512_mask_mov_pd(_mm512_div_pd(one, dz), flat_z, zero);
    const long at = q.size;
    _mm512_mask_compressstoreu_pd(q.ox.data() + at, valid, ox);
    _mm512_mask_compressstoreu_pd(q.oy.data() + at, valid, oy);
    _mm512_mask_compressstoreu_pd(q.oz.data() + at, valid, oz);
    _mm512_mask_compressstoreu_pd(q.dx.data() + at, valid, dx);
    _mm512_mask_compressstoreu_pd(q.dy.data() + at, valid, dy);
    _mm512_mask_compressstoreu_pd(q.dz.data() + at, valid, dz);
    _mm512_mask_compressstoreu_pd(q.inv_dx.data() + at, valid, inv_dx);
    _mm512_mask_compressstoreu_pd(q.inv_dy.data() + at, valid, inv_dy);
    _mm512_mask_compressstoreu_pd(q.inv_dz.data() + at, valid, inv_dz);
    _mm512_mask_compressstoreu_pd(q.t_lo.data() + at, valid, t_lo);
    _mm512_mask_compressstoreu_pd(q.t_hi.data() + at, valid, t_hi);
    _mm256_mask_compressstoreu_epi32(q.sx.data() + at, valid, sx);
    _mm256_mask_compressstoreu_epi32(q.sy.data() + at, valid, sy);
    _mm512_mask_compressstoreu_epi64(q.id.data() + at, valid,
                                     _mm512_add_epi64(_mm512_set1_epi64(k), _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7)));
    q.size += __builtin_popcount(valid);
    for (__mmask8 missed = lanes & ~valid; missed; missed &= static_cast<__mmask8>(missed - 1))
      out[k + __builtin_ctz(missed)] = -1.0f;
  }
}

}  // namespace

SIMLOC_AVX512 void PacketCast(const PacketCastMap& m, const Ray* rays, long n, double max_range_m, float* out) {
  const MapGrid& g = *m.grid;
  const ZRangePyramid& pyr = *m.pyramid;
  const int top = static_cast<int>(pyr.levels.size());
  const int f = pyr.factor;
  // Per level (0 = cells): line spacing, its inverse, columns, rows, block array.
  alignas(64) double s_tab[8] = {}, inv_tab[8] = {};
  alignas(64) int64_t base_tab[8] = {};
  alignas(32) int32_t cols_tab[8] = {}, rows_tab[8] = {};
  s_tab[0] = g.cell_m;
  inv_tab[0] = 1.0 / g.cell_m;  // GridRay::inv_cell
  cols_tab[0] = g.cols;
  rows_tab[0] = g.rows;
  for (int l = 1; l <= top; ++l) {
    const ZRangePyramid::Level& level = pyr.levels[l - 1];
    s_tab[l] = level.block_m;
    inv_tab[l] = level.inv_block_m;
    cols_tab[l] = level.cols;
    rows_tab[l] = level.rows;
    base_tab[l] = static_cast<int64_t>(reinterpret_cast<uintptr_t>(level.blocks.data()));
  }
  const __m512d s_tab_v = _mm512_load_pd(s_tab), inv_tab_v = _mm512_load_pd(inv_tab);
  const __m512i base_tab_v = _mm512_load_si512(base_tab);
  const __m256i cols_tab_v = _mm256_load_si256(reinterpret_cast<const __m256i*>(cols_tab));
  const __m256i rows_tab_v = _mm256_load_si256(reinterpret_cast<const __m256i*>(rows_tab));
  const double z_lo_map = double(pyr.global_min_bottom_m) - kSkipSlackM;
  const double z_hi_map = double(pyr.global_max_top_m) + kSkipSlackM;
  const __m512d gx = _mm512_set1_pd(g.origin_x_m), gy = _mm512_set1_pd(g.origin_y_m);
  const __m512d inf = _mm512_set1_pd(kInf), minus_inf = _mm512_set1_pd(-kInf), zero = _mm512_setzero_pd();
  const __m256i zero_i = _mm256_setzero_si256(), one_i = _mm256_set1_epi32(1), f_i = _mm256_set1_epi32(f);
  const __m256i f1_i = _mm256_set1_epi32(f - 1), top_i = _mm256_set1_epi32(top);
  const __m256i top_cols_hi = _mm256_set1_epi32(cols_tab[top] - 1), top_rows_hi = _mm256_set1_epi32(rows_tab[top] - 1);
  const __m256i tiles_x = _mm256_set1_epi32(static_cast<int32_t>(m.tiles_x)), three = _mm256_set1_epi32(3);

  thread_local RayQueue queue;
  queue.Resize(n);
  PrepareRays(g, rays, n, max_range_m, z_lo_map, z_hi_map, out, queue);
  long next = 0;
  Lanes packs[kPackets];
  for (Lanes& P : packs) {
    P.ox = P.oy = P.oz = P.dx = P.dy = P.dz = P.idx = P.idy = P.idz = P.t_lo = P.t_hi = zero;
    P.tx = P.ty = P.ex = P.ey = P.tend = P.tcur = P.za = zero;
    P.sx = P.sy = P.xn = P.yn = P.L = P.i = P.j = P.ilo = P.ihi = P.jlo = P.jhi = zero_i;
    for (int l = 0; l < 8; ++l) P.si[l] = zero_i, P.sj[l] = zero_i, P.st[l] = zero;
    P.active = P.setup = P.wait = 0;
    P.ray_id = _mm512_setzero_si512();
  }

  // Puts the next rays into the lanes of `lanes`; lanes left without a ray go idle.
  auto refill = [&](Lanes& P, __mmask8 lanes) __attribute__((target("avx512f,avx512vl"), always_inline)) {
    SIMLOC_LANE_REFS(P);
    // The next queued rays into the free lanes, in lane order (expand loads).
    const long take = std::min<long>(__builtin_popcount(lanes), queue.size - next);
    __mmask8 filled = 0;
    for (unsigned rest = lanes, c = 0; c < take; ++c, rest &= rest - 1) filled |= static_cast<__mmask8>(rest & (0u - rest));
    active &= static_cast<__mmask8>(~lanes);
    if (!filled) return;
    ox = _mm512_mask_expandloadu_pd(ox, filled, queue.ox.data() + next);
    oy = _mm512_mask_expandloadu_pd(oy, filled, queue.oy.data() + next);
    oz = _mm512_mask_expandloadu_pd(oz, filled, queue.oz.data() + next);
    dx = _mm512_mask_expandloadu_pd(dx, filled, queue.dx.data() + next);
    dy = _mm512_mask_expandloadu_pd(dy, filled, queue.dy.data() + next);
    dz = _mm512_mask_expandloadu_pd(dz, filled, queue.dz.data() + next);
    idx = _mm512_mask_expandloadu_pd(idx, filled, queue.inv_dx.data() + next);
    idy = _mm512_mask_expandloadu_pd(idy, filled, queue.inv_dy.data() + next);
    idz = _mm512_mask_expandloadu_pd(idz, filled, queue.inv_dz.data() + next);
    t_lo = _mm512_mask_expandloadu_pd(t_lo, filled, queue.t_lo.data() + next);
    t_hi = _mm512_mask_expandloadu_pd(t_hi, filled, queue.t_hi.data() + next);
    sx = _mm256_mask_expandloadu_epi32(sx, filled, queue.sx.data() + next);
    sy = _mm256_mask_expandloadu_epi32(sy, filled, queue.sy.data() + next);
    ray_id = _mm512_mask_expandloadu_epi64(ray_id, filled, queue.id.data() + next);
    next += take;
    xn = _mm256_mask_mov_epi32(xn, filled, _mm256_mask_mov_epi32(zero_i, _mm256_cmpgt_epi32_mask(sx, zero_i), one_i));
    yn = _mm256_mask_mov_epi32(yn, filled, _mm256_mask_mov_epi32(zero_i, _mm256_cmpgt_epi32_mask(sy, zero_i), one_i));
    // The walk of the top level over the whole grid, from t_lo to t_hi.
    L = _mm256_mask_mov_epi32(L, filled, top_i);
    ilo = _mm256_mask_mov_epi32(ilo, filled, zero_i);
    jlo = _mm256_mask_mov_epi32(jlo, filled, zero_i);
    ihi = _mm256_mask_mov_epi32(ihi, filled, top_cols_hi);
    jhi = _mm256_mask_mov_epi32(jhi, filled, top_rows_hi);
    tend = _mm512_mask_mov_pd(tend, filled, t_hi);
    tcur = _mm512_mask_mov_pd(tcur, filled, t_lo);
    za = _mm512_mask_mov_pd(za, filled, _mm512_add_pd(oz, _mm512_mul_pd(dz, t_lo)));
    setup |= filled;
    wait &= static_cast<__mmask8>(~filled);
    active |= filled;
  };

  // Sets up the lanes that start a walk at their level and prefetches what every lane reads next.
  auto prepare = [&](Lanes& P) __attribute__((target("avx512f,avx512vl"), always_inline)) {
    SIMLOC_LANE_REFS(P);
    // A walk starting at this level (a new ray, or a descent): its first block or cell and its exit parameters.
    // Done at the end of a step so that the next step's loads can be prefetched now.
    {
      const __mmask8 sx_nz = _mm256_cmpneq_epi32_mask(sx, zero_i), sy_nz = _mm256_cmpneq_epi32_mask(sy, zero_i);
      const __m512i L64 = _mm512_cvtepi32_epi64(L);
      const __m512d s = _mm512_permutexvar_pd(L64, s_tab_v), inv = _mm512_permutexvar_pd(L64, inv_tab_v);
      const __m512d xs = _mm512_add_pd(ox, _mm512_mul_pd(dx, tcur)), ys = _mm512_add_pd(oy, _mm512_mul_pd(dy, tcur));
      i = _mm256_mask_mov_epi32(i, setup, ClampedFloor(_mm512_mul_pd(_mm512_sub_pd(xs, gx), inv), ilo, ihi));
      j = _mm256_mask_mov_epi32(j, setup, ClampedFloor(_mm512_mul_pd(_mm512_sub_pd(ys, gy), inv), jlo, jhi));
      tx = _mm512_mask_mov_pd(tx, setup, _mm512_mask_mov_pd(inf, sx_nz, LineT(gx, _mm256_add_epi32(i, xn), s, ox, idx)));
      ty = _mm512_mask_mov_pd(ty, setup, _mm512_mask_mov_pd(inf, sy_nz, LineT(gy, _mm256_add_epi32(j, yn), s, oy, idy)));
      const __mmask8 cells = setup & _mm256_cmpeq_epi32_mask(L, zero_i);
      if (cells) {
        const __m256i ix = _mm256_sub_epi32(_mm256_add_epi32(i, one_i), xn), jy = _mm256_sub_epi32(_mm256_add_epi32(j, one_i), yn);
        ex = _mm512_mask_mov_pd(ex, cells, _mm512_mask_mov_pd(minus_inf, sx_nz, LineT(gx, ix, s, ox, idx)));
        ey = _mm512_mask_mov_pd(ey, cells, _mm512_mask_mov_pd(minus_inf, sy_nz, LineT(gy, jy, s, oy, idy)));
      }
      setup = 0;
    }
    // The next step's cell record or block, for every lane: fetched while the other packets step.
    {
      const __m256i slot = _mm256_add_epi32(
          _mm256_slli_epi32(_mm256_add_epi32(_mm256_mullo_epi32(_mm256_srli_epi32(j, 2), tiles_x), _mm256_srli_epi32(i, 2)), 4),
          _mm256_add_epi32(_mm256_slli_epi32(_mm256_and_si256(j, three), 2), _mm256_and_si256(i, three)));
      const __m512i cell_addr = _mm512_add_epi64(_mm512_set1_epi64(static_cast<int64_t>(reinterpret_cast<uintptr_t>(m.cast_cells))),
                                                 _mm512_slli_epi64(_mm512_cvtepi32_epi64(slot), 3));
      const __m512i Lq = _mm512_cvtepi32_epi64(L);
      const __m256i cols = _mm256_permutevar8x32_epi32(cols_tab_v, L);
      const __m512i offset = _mm512_cvtepi32_epi64(_mm256_add_epi32(_mm256_mullo_epi32(j, cols), i));
      const __m512i block_addr = _mm512_add_epi64(_mm512_permutexvar_epi64(Lq, base_tab_v), _mm512_slli_epi64(offset, 5));
      const __mmask8 cells = active & _mm256_cmpeq_epi32_mask(L, zero_i);
      const __m512i addr = _mm512_mask_mov_epi64(block_addr, cells, cell_addr);
      // Extracts, not a store and eight loads: a vector store does not forward to narrower loads here.
      const __m256i lo = _mm512_castsi512_si256(addr), hi = _mm512_extracti64x4_epi64(addr, 1);
      auto fetch = [](__m128i pair) __attribute__((target("avx512f,avx512vl"), always_inline)) {
        _mm_prefetch(reinterpret_cast<const char*>(static_cast<uintptr_t>(_mm_cvtsi128_si64(pair))), _MM_HINT_T0);
        _mm_prefetch(reinterpret_cast<const char*>(static_cast<uintptr_t>(_mm_extract_epi64(pair, 1))), _MM_HINT_T0);
      };
      // A prefetch never faults, so idle lanes need no test.
      fetch(_mm256_castsi256_si128(lo));
      fetch(_mm256_extracti128_si256(lo, 1));
      fetch(_mm256_castsi256_si128(hi));
      fetch(_mm256_extracti128_si256(hi, 1));
    }
  };
  for (Lanes& P : packs) {
    refill(P, 0xff);
    prepare(P);
  }
  // One step of every lane of one packet.
  auto step = [&](Lanes& P) __attribute__((target("avx512f,avx512vl"), always_inline)) {
    SIMLOC_LANE_REFS(P);
    if (!active) return;
    const __mmask8 sx_nz = _mm256_cmpneq_epi32_mask(sx, zero_i), sy_nz = _mm256_cmpneq_epi32_mask(sy, zero_i);
#ifdef SIMLOC_MAP_STATS
    ++g_walk_steps[4];
    g_walk_steps[5] += __builtin_popcount(active);
    g_walk_steps[6] += __builtin_popcount(setup);
#endif
    const __m512i L64 = _mm512_cvtepi32_epi64(L);
    const __m512d s = _mm512_permutexvar_pd(L64, s_tab_v);
    const __m512d t_exit = StdMin(tx, ty);
    const __mmask8 at_cells = active & _mm256_cmpeq_epi32_mask(L, zero_i);
    const __mmask8 at_blocks = active & ~at_cells;

    // Level 0: the cell test, as MlsMap's cell_hit.
    __mmask8 hit = 0, waiting = 0;
    __m512d t_hit = zero;
    {
      const __m512d t_enter = StdMax(ex, ey);
      const __m512d t0 = StdMax(t_enter, t_lo), t1 = StdMin(t_exit, t_hi);
      const __mmask8 test = at_cells & _mm512_cmp_pd_mask(t0, t1, _CMP_LE_OQ);
      {
        const __m256i slot = _mm256_add_epi32(
            _mm256_slli_epi32(_mm256_add_epi32(_mm256_mullo_epi32(_mm256_srli_epi32(j, 2), tiles_x), _mm256_srli_epi32(i, 2)), 4),
            _mm256_add_epi32(_mm256_slli_epi32(_mm256_and_si256(j, three), 2), _mm256_and_si256(i, three)));
        const __m512i rec = _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), test, slot, m.cast_cells, 8);
        // A multi-patch record's top holds a patch index, a denormal float: converting it would cost a microcode
        // assist, so the NaN depth is found in the integer bits and only single-patch records are converted.
        const __m256i depth_bits = _mm512_cvtepi64_epi32(_mm512_srli_epi64(rec, 32));
        const __mmask8 multi =
            test & _mm256_cmpgt_epi32_mask(_mm256_and_si256(depth_bits, _mm256_set1_epi32(0x7fffffff)), _mm256_set1_epi32(0x7f800000));
        const __mmask8 single = test & ~multi;
        const __m512d top_m = _mm512_maskz_cvtps_pd(single, _mm256_castsi256_ps(_mm512_cvtepi64_epi32(rec)));
        const __m512d depth_m = _mm512_maskz_cvtps_pd(single, _mm256_castsi256_ps(depth_bits));
        const __mmask8 origin_in_cell = _mm512_cmp_pd_mask(t_enter, zero, _CMP_LE_OQ) & _mm512_cmp_pd_mask(t_exit, zero, _CMP_GE_OQ);
        {
          const __m512d bottom = _mm512_sub_pd(top_m, depth_m);
          const __m512d z0 = _mm512_add_pd(oz, _mm512_mul_pd(dz, t0)), z1 = _mm512_add_pd(oz, _mm512_mul_pd(dz, t1));
          const __m512d z_lo = StdMin(z0, z1), z_hi = StdMax(z0, z1);
          __mmask8 miss = _mm512_cmp_pd_mask(z_hi, bottom, _CMP_LT_OQ) | _mm512_cmp_pd_mask(z_lo, top_m, _CMP_GT_OQ);
          miss |= origin_in_cell & _mm512_cmp_pd_mask(bottom, oz, _CMP_LT_OQ) & _mm512_cmp_pd_mask(oz, top_m, _CMP_LT_OQ);
          const __mmask8 up = _mm512_cmp_pd_mask(dz, zero, _CMP_GT_OQ), down = _mm512_cmp_pd_mask(dz, zero, _CMP_LT_OQ);
          __m512d t = t0;
          t = _mm512_mask_mov_pd(t, up, StdMax(t0, _mm512_mul_pd(_mm512_sub_pd(bottom, oz), idz)));
          t = _mm512_mask_mov_pd(t, down, StdMax(t0, _mm512_mul_pd(_mm512_sub_pd(top_m, oz), idz)));
          t = StdMin(t, t1);
          const __mmask8 single_hit = single & ~miss;
          t_hit = _mm512_mask_mov_pd(t_hit, single_hit, t);
          hit |= single_hit;
        }
        // A multi-patch cell's patches are a second, dependent load (often a cache miss): the lane first only
        // prefetches them and waits a step (the other packets run meanwhile), then tests them.
        const __mmask8 first_visit = multi & ~wait;
        if (multi) {
          // Lane values by permutes, not a vector store and scalar loads (which would stall on store forwarding).
          auto lane_f = [](__m512d v, int lane) __attribute__((target("avx512f,avx512vl"), always_inline)) {
            return _mm512_cvtsd_f64(_mm512_permutexvar_pd(_mm512_set1_epi64(lane), v));
          };
          for (__mmask8 rest = multi; rest; rest &= static_cast<__mmask8>(rest - 1)) {
            const int lane = __builtin_ctz(rest);
            const uint64_t record = static_cast<uint64_t>(
                _mm_cvtsi128_si64(_mm512_castsi512_si128(_mm512_permutexvar_epi64(_mm512_set1_epi64(lane), rec))));
            if ((first_visit >> lane) & 1) {
              _mm_prefetch(reinterpret_cast<const char*>(m.patches + static_cast<uint32_t>(record)), _MM_HINT_T0);
              continue;
            }
            const double t = MultiPatchHit(m, record, lane_f(oz, lane), lane_f(dz, lane), lane_f(idz, lane),
                                           lane_f(t0, lane), lane_f(t1, lane), (origin_in_cell >> lane) & 1);
            if (t >= 0.0) {
              const __mmask8 bit = static_cast<__mmask8>(1u << lane);
              t_hit = _mm512_mask_mov_pd(t_hit, bit, _mm512_set1_pd(t));
              hit |= bit;
            }
          }
        }
        waiting = first_visit;
      }
    }

    wait = waiting;

    // Levels >= 1: the block test.
    __mmask8 descend = 0;
    __m512d zb = zero;
    {
      const __m512d t_end = StdMin(t_exit, tend);
      zb = _mm512_add_pd(oz, _mm512_mul_pd(dz, t_end));
      const __mmask8 test = at_blocks;
      {
        const __m512d z_lo = StdMin(za, zb), z_hi = StdMax(za, zb);
        const __m256i cols = _mm256_permutevar8x32_epi32(cols_tab_v, L);
        const __m512i offset = _mm512_cvtepi32_epi64(_mm256_add_epi32(_mm256_mullo_epi32(j, cols), i));
        const __m512i addr = _mm512_add_epi64(_mm512_permutexvar_epi64(L64, base_tab_v), _mm512_slli_epi64(offset, 5));
        __m512d min_bottom, max_top, band_lo, band_hi;
        LoadBlocks(addr, test, min_bottom, max_top, band_lo, band_hi);
        const __mmask8 touches = _mm512_cmp_pd_mask(z_hi, min_bottom, _CMP_GE_OQ) &
                                 _mm512_cmp_pd_mask(z_lo, max_top, _CMP_LE_OQ) &
                                 ~(_mm512_cmp_pd_mask(z_lo, band_lo, _CMP_GT_OQ) & _mm512_cmp_pd_mask(z_hi, band_hi, _CMP_LT_OQ));
        descend = test & touches;
      }
      {
        for (int l = 1; l <= top; ++l) {
          const __mmask8 here = descend & _mm256_cmpeq_epi32_mask(L, _mm256_set1_epi32(l));
          si[l] = _mm256_mask_mov_epi32(si[l], here, i);
          sj[l] = _mm256_mask_mov_epi32(sj[l], here, j);
          st[l] = _mm512_mask_mov_pd(st[l], here, tend);
        }
        L = _mm256_mask_sub_epi32(L, descend, L, one_i);
        const __m256i child_cols = _mm256_permutevar8x32_epi32(cols_tab_v, L);
        const __m256i child_rows = _mm256_permutevar8x32_epi32(rows_tab_v, L);
        const __m256i i0 = _mm256_mullo_epi32(i, f_i), j0 = _mm256_mullo_epi32(j, f_i);
        ilo = _mm256_mask_mov_epi32(ilo, descend, i0);
        jlo = _mm256_mask_mov_epi32(jlo, descend, j0);
        ihi = _mm256_mask_mov_epi32(ihi, descend, _mm256_min_epi32(_mm256_add_epi32(i0, f1_i), _mm256_sub_epi32(child_cols, one_i)));
        jhi = _mm256_mask_mov_epi32(jhi, descend, _mm256_min_epi32(_mm256_add_epi32(j0, f1_i), _mm256_sub_epi32(child_rows, one_i)));
        tend = _mm512_mask_mov_pd(tend, descend, t_end);
        setup = descend;
      }
    }

    // Every other lane steps on at its level, or leaves it; a lane that leaves its level resumes the level above
    // in the same pass (the nested walk's parent after a child that found nothing), possibly several levels up.
    __mmask8 advance = active & ~hit & ~descend & ~waiting;
    __mmask8 done = hit;
    __m512d s_cur = s, t_exit_cur = t_exit, zb_cur = zb;
    __mmask8 cells_cur = at_cells;
    for (;;) {
      const __mmask8 leave = advance & _mm512_cmp_pd_mask(t_exit_cur, tend, _CMP_GE_OQ);
      const __mmask8 step = advance & ~leave;
      const __mmask8 step_blocks = step & ~cells_cur;
      tcur = _mm512_mask_mov_pd(tcur, step_blocks, t_exit_cur);
      za = _mm512_mask_mov_pd(za, step_blocks, zb_cur);
      const __mmask8 x_first = _mm512_cmp_pd_mask(tx, ty, _CMP_LE_OQ);
      const __mmask8 mx = step & x_first, my = step & ~x_first;
      i = _mm256_mask_add_epi32(i, mx, i, sx);
      j = _mm256_mask_add_epi32(j, my, j, sy);
      const __mmask8 out_of_box = (mx & (_mm256_cmpgt_epi32_mask(ilo, i) | _mm256_cmpgt_epi32_mask(i, ihi))) |
                                  (my & (_mm256_cmpgt_epi32_mask(jlo, j) | _mm256_cmpgt_epi32_mask(j, jhi)));
      const __mmask8 mx2 = mx & ~out_of_box, my2 = my & ~out_of_box;
      ex = _mm512_mask_mov_pd(ex, mx2 & cells_cur, tx);
      ey = _mm512_mask_mov_pd(ey, my2 & cells_cur, ty);
      tx = _mm512_mask_mov_pd(tx, mx2, LineT(gx, _mm256_add_epi32(i, xn), s_cur, ox, idx));
      ty = _mm512_mask_mov_pd(ty, my2, LineT(gy, _mm256_add_epi32(j, yn), s_cur, oy, idy));

      // Leaving a level: resume the one above, or the ray is done.
      const __mmask8 up = leave | out_of_box;
      if (!up) break;
      L = _mm256_mask_add_epi32(L, up, L, one_i);
      const __mmask8 finished = up & _mm256_cmpgt_epi32_mask(L, top_i);
      const __mmask8 back = up & ~finished;
      done |= finished;
      if (!back) break;
      for (int l = 1; l <= top; ++l) {
        const __mmask8 here = back & _mm256_cmpeq_epi32_mask(L, _mm256_set1_epi32(l));
        i = _mm256_mask_mov_epi32(i, here, si[l]);
        j = _mm256_mask_mov_epi32(j, here, sj[l]);
        tend = _mm512_mask_mov_pd(tend, here, st[l]);
        if (l == top) {
          ilo = _mm256_mask_mov_epi32(ilo, here, zero_i);
          jlo = _mm256_mask_mov_epi32(jlo, here, zero_i);
          ihi = _mm256_mask_mov_epi32(ihi, here, top_cols_hi);
          jhi = _mm256_mask_mov_epi32(jhi, here, top_rows_hi);
        } else {
          const __m256i i0 = _mm256_mullo_epi32(si[l + 1], f_i), j0 = _mm256_mullo_epi32(sj[l + 1], f_i);
          ilo = _mm256_mask_mov_epi32(ilo, here, i0);
          jlo = _mm256_mask_mov_epi32(jlo, here, j0);
          ihi = _mm256_mask_mov_epi32(ihi, here, _mm256_min_epi32(_mm256_add_epi32(i0, f1_i), _mm256_set1_epi32(cols_tab[l] - 1)));
          jhi = _mm256_mask_mov_epi32(jhi, here, _mm256_min_epi32(_mm256_add_epi32(j0, f1_i), _mm256_set1_epi32(rows_tab[l] - 1)));
        }
      }
      s_cur = _mm512_permutexvar_pd(_mm512_cvtepi32_epi64(L), s_tab_v);
      tx = _mm512_mask_mov_pd(tx, back, _mm512_mask_mov_pd(inf, sx_nz, LineT(gx, _mm256_add_epi32(i, xn), s_cur, ox, idx)));
      ty = _mm512_mask_mov_pd(ty, back, _mm512_mask_mov_pd(inf, sy_nz, LineT(gy, _mm256_add_epi32(j, yn), s_cur, oy, idy)));
      // The resumed block's exit and height there, as its own step computed them before it descended.
      advance = back;
      cells_cur = 0;
      t_exit_cur = StdMin(tx, ty);
      zb_cur = _mm512_add_pd(oz, _mm512_mul_pd(dz, StdMin(t_exit_cur, tend)));
    }

    if (done) {
      const __m256 range = _mm256_mask_mov_ps(_mm256_set1_ps(-1.0f), hit, _mm512_cvtpd_ps(t_hit));
      _mm512_mask_i64scatter_ps(out, done, ray_id, range, 4);
      refill(P, done);
    }
    prepare(P);
  };
  // Several packets in flight: each step is one long dependency chain (gather, test, next index), so the core
  // overlaps the packets' chains.
  for (;;) {
    bool any = false;
    for (Lanes& P : packs) {
      step(P);
      any = any || P.active;
    }
    if (!any) break;
  }
}

}  // namespace simloc::internal
