// Lamp lightmap baking (see lightmap.h).
#include "render/internal/lightmap.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace simloc::render::internal {
namespace {

constexpr float kBoxSlackM = 0.05f;   // as the scene shader's box test (renderer.cc)
constexpr float kFlatCos = 0.9999f;   // vertex normals this close to the face normal: a flat face
constexpr float kMaxScale = 4.0f;     // irradiance stored up to this; albedo >= 0.25 clips to white before it

// Gamma 2 (the stored value is sqrt(irradiance / scale)), decoded by the scene shader squaring the filtered sample.
float EncodeGamma2(float c) { return std::sqrt(std::clamp(c, 0.0f, 1.0f)); }

struct Chart {
  int mesh = 0;
  std::vector<int> triangles;  // indices into the mesh's triangle list
  bool flat = true;
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  Eigen::Vector3f origin = Eigen::Vector3f::Zero(), eu = Eigen::Vector3f::UnitX(), ev = Eigen::Vector3f::UnitY();
  float u_min = 0, v_min = 0, u_ext = 0, v_ext = 0;
  int w = 2, h = 2;  // texels inside the border
  int x0 = 0, y0 = 0;  // atlas position of the border's corner
};

// Orthonormal basis of the plane with normal n.
void PlaneBasis(const Eigen::Vector3f& n, Eigen::Vector3f& eu, Eigen::Vector3f& ev) {
  int a = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(n[i]) < std::abs(n[a])) a = i;
  }
  eu = n.cross(Eigen::Vector3f::Unit(a)).normalized();
  ev = n.cross(eu);
}

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

Eigen::Vector3f LampIrradiance(const std::vector<PointLight>& lights, uint32_t mask, const Eigen::Vector3f& p,
                               const Eigen::Vector3f& n) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  const int count = std::min<int>(static_cast<int>(lights.size()), kMaxPointLights);
  for (int i = 0; i < count; ++i) {
    if ((mask & (1u << i)) == 0) continue;
    const PointLight& light = lights[i];
    if (!light.bounds_world.isEmpty()) {
      const Eigen::Vector3f lo = light.bounds_world.min() - Eigen::Vector3f::Constant(kBoxSlackM);
      const Eigen::Vector3f hi = light.bounds_world.max() + Eigen::Vector3f::Constant(kBoxSlackM);
      if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
    }
    const Eigen::Vector3f d = light.position_world_m - p;
    const float d2 = std::max(d.squaredNorm(), 0.04f);
    const float inv_d = 1.0f / std::sqrt(d2);
    const Eigen::Vector3f l = d * inv_d;
    const float nl = n.dot(l);
    if (!(nl > 0.0f)) continue;
    const float x = d2 / std::max(light.range_m * light.range_m, 1e-6f);
    const float window = std::clamp(1.0f - x * x, 0.0f, 1.0f);
    const Eigen::Vector3f dir = light.direction_world.norm() > 1e-6f ? light.direction_world.normalized()
                                                                     : Eigen::Vector3f(0.0f, 0.0f, -1.0f);
    const float spread = std::clamp(light.spread, 0.0f, 1.0f);
    const float lobe = (1.0f - spread) + spread * std::max(-l.dot(dir), 0.0f);
    const float k = window * window * lobe * inv_d * inv_d;
    if (!(k > 0.0f)) continue;
    sum += light.color.cwiseMax(0.0f) * (k * nl);
  }
  return sum;
}

float DecodeLightmapSample(float sample, float scale) { return sample * sample * scale; }

LightmapBake BakeLampLightmap(const std::vector<float>& vertices8, const std::vector<LightmapMeshInput>& meshes,
                              const std::vector<PointLight>& lights, float texels_per_m, std::size_t max_texels) {
  const std::size_t vertex_count = vertices8.size() / 8;
  auto pos = [&](uint32_t v) { return Eigen::Vector3f(vertices8[8 * v], vertices8[8 * v + 1], vertices8[8 * v + 2]); };
  auto nrm = [&](uint32_t v) {
    const Eigen::Vector3f n(vertices8[8 * v + 3], vertices8[8 * v + 4], vertices8[8 * v + 5]);
    return n.norm() > 1e-12f ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f::UnitZ();
  };

  // Charts.
  std::vector<Chart> charts;
  std::vector<int> first_flat(vertex_count, -1);
  for (int mi = 0; mi < static_cast<int>(meshes.size()); ++mi) {
    const std::vector<uint32_t>& idx = meshes[mi].indices;
    if (idx.size() % 3 != 0) throw std::invalid_argument("lightmap: index count is not a multiple of 3");
    for (uint32_t v : idx) {
      if (v >= vertex_count) throw std::invalid_argument("lightmap: index out of range");
    }
    const int tris = static_cast<int>(idx.size() / 3);
    std::vector<Eigen::Vector3f> face_normal(tris);
    std::vector<char> flat(tris, 0);
    std::vector<int> parent(tris);
    std::iota(parent.begin(), parent.end(), 0);
    for (int t = 0; t < tris; ++t) {
      const uint32_t a = idx[3 * t], b = idx[3 * t + 1], c = idx[3 * t + 2];
      const Eigen::Vector3f cr = (pos(b) - pos(a)).cross(pos(c) - pos(a));
      const float len = cr.norm();
      if (len > 1e-10f) {
        face_normal[t] = cr / len;
        flat[t] = nrm(a).dot(face_normal[t]) >= kFlatCos && nrm(b).dot(face_normal[t]) >= kFlatCos &&
                  nrm(c).dot(face_normal[t]) >= kFlatCos;
      } else {
        const Eigen::Vector3f s = nrm(a) + nrm(b) + nrm(c);
        face_normal[t] = s.norm() > 1e-6f ? Eigen::Vector3f(s.normalized()) : Eigen::Vector3f::UnitZ();
      }
      if (!flat[t]) continue;
      // Flat triangles that share a vertex have that vertex's normal, so they lie in one plane: one chart.
      for (int k = 0; k < 3; ++k) {
        int& f = first_flat[idx[3 * t + k]];
        if (f < 0) {
          f = t;
        } else {
          parent[Find(parent, t)] = Find(parent, f);
        }
      }
    }
    for (uint32_t v : idx) first_flat[v] = -1;
    std::vector<int> chart_of_root(tris, -1);
    for (int t = 0; t < tris; ++t) {
      const int r = flat[t] ? Find(parent, t) : t;
      if (chart_of_root[r] < 0) {
        chart_of_root[r] = static_cast<int>(charts.size());
        Chart c;
        c.mesh = mi;
        c.flat = flat[t] != 0;
        c.normal = face_normal[t];
        c.origin = pos(idx[3 * t]);
        PlaneBasis(c.normal, c.eu, c.ev);
        charts.push_back(c);
      }
      charts[chart_of_root[r]].triangles.push_back(t);
    }
  }

  // Chart extents on their planes.
  for (Chart& c : charts) {
    const std::vector<uint32_t>& idx = meshes[c.mesh].indices;
    float u0 = 1e30f, u1 = -1e30f, v0 = 1e30f, v1 = -1e30f;
    for (int t : c.triangles) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3f q = pos(idx[3 * t + k]) - c.origin;
        const float u = q.dot(c.eu), v = q.dot(c.ev);
        u0 = std::min(u0, u);
        u1 = std::max(u1, u);
        v0 = std::min(v0, v);
        v1 = std::max(v1, v);
      }
    }
    c.u_min = u0;
    c.v_min = v0;
    c.u_ext = u1 - u0;
    c.v_ext = v1 - v0;
  }

  // Sizes and packing (shelves, tallest first); the density drops until the atlas fits max_texels.
  LightmapBake out;
  float density = texels_per_m;
  int atlas_w = 0, atlas_h = 0;
  for (int attempt = 0;; ++attempt) {
    std::size_t area = 0;
    int widest = 0;
    for (Chart& c : charts) {
      auto texels = [&](float ext) {
        return std::clamp(static_cast<int>(std::ceil(ext * density - 1e-4f)) + 1, 2, 4000);
      };
      c.w = texels(c.u_ext);
      c.h = texels(c.v_ext);
      area += static_cast<std::size_t>(c.w + 2) * (c.h + 2);
      widest = std::max(widest, c.w + 2);
    }
    atlas_w = std::max(widest, static_cast<int>(std::bit_ceil(static_cast<unsigned>(std::ceil(std::sqrt(area * 1.1))))));
    atlas_w = std::min(atlas_w, 8192);
    std::vector<int> order(charts.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return charts[a].h > charts[b].h; });
    int x = 0, y = 0, shelf = 0;
    for (int ci : order) {
      Chart& c = charts[ci];
      if (x + c.w + 2 > atlas_w) {
        x = 0;
        y += shelf;
        shelf = 0;
      }
      c.x0 = x;
      c.y0 = y;
      x += c.w + 2;
      shelf = std::max(shelf, c.h + 2);
    }
    atlas_h = std::max(1, y + shelf);
    if (static_cast<std::size_t>(atlas_w) * atlas_h <= max_texels || attempt >= 8 || density < 0.05f) break;
    density *= 0.95f * static_cast<float>(std::sqrt(static_cast<double>(max_texels) / (double(atlas_w) * atlas_h)));
  }
  out.width_px = atlas_w;
  out.height_px = atlas_h;
  out.charts = static_cast<int>(charts.size());
  for (const Chart& c : charts) out.chart_rects.push_back({c.mesh, c.x0, c.y0, c.w + 2, c.h + 2});
  out.texels_per_m = density;

  // Bake: the irradiance at every texel centre (the border extrapolates the chart's plane and normals).
  std::vector<Eigen::Vector3f> irradiance(static_cast<std::size_t>(atlas_w) * atlas_h, Eigen::Vector3f::Zero());
  out.texel_position_world_m.assign(irradiance.size(), Eigen::Vector3f::Zero());
  out.texel_normal_world.assign(irradiance.size(), Eigen::Vector3f::Zero());
  float max_e = 0.0f;
  for (const Chart& c : charts) {
    const std::vector<uint32_t>& idx = meshes[c.mesh].indices;
    const uint32_t mask = meshes[c.mesh].lamp_mask;
    const float su = c.u_ext / (c.w - 1), sv = c.v_ext / (c.h - 1);
    // Curved surfaces: one triangle, normals interpolated across it as the rasteriser does.
    std::array<Eigen::Vector2f, 3> corner_uv;
    std::array<Eigen::Vector3f, 3> corner_n;
    float det = 0.0f;
    if (!c.flat) {
      const int t = c.triangles.front();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3f q = pos(idx[3 * t + k]) - c.origin;
        corner_uv[k] = {q.dot(c.eu), q.dot(c.ev)};
        corner_n[k] = nrm(idx[3 * t + k]);
      }
      det = (corner_uv[1] - corner_uv[0]).x() * (corner_uv[2] - corner_uv[0]).y() -
            (corner_uv[1] - corner_uv[0]).y() * (corner_uv[2] - corner_uv[0]).x();
    }
    for (int j = -1; j <= c.h; ++j) {
      for (int i = -1; i <= c.w; ++i) {
        const float u = c.u_min + i * su, v = c.v_min + j * sv;
        const Eigen::Vector3f p = c.origin + c.eu * u + c.ev * v;
        Eigen::Vector3f n = c.normal;
        if (!c.flat && std::abs(det) > 1e-12f) {
          const Eigen::Vector2f r = Eigen::Vector2f(u, v) - corner_uv[0];
          const Eigen::Vector2f e1 = corner_uv[1] - corner_uv[0], e2 = corner_uv[2] - corner_uv[0];
          const float b1 = (r.x() * e2.y() - r.y() * e2.x()) / det;
          const float b2 = (e1.x() * r.y() - e1.y() * r.x()) / det;
          const Eigen::Vector3f s = corner_n[0] * (1.0f - b1 - b2) + corner_n[1] * b1 + corner_n[2] * b2;
          if (s.norm() > 1e-6f) n = s.normalized();
        }
        const Eigen::Vector3f e = LampIrradiance(lights, mask, p, n);
        const std::size_t texel = static_cast<std::size_t>(c.y0 + 1 + j) * atlas_w + (c.x0 + 1 + i);
        irradiance[texel] = e;
        out.texel_position_world_m[texel] = p;
        out.texel_normal_world[texel] = n;
        if (i >= 0 && i < c.w && j >= 0 && j < c.h) max_e = std::max(max_e, e.maxCoeff());
      }
    }
  }
  out.scale = std::clamp(max_e, 1e-3f, kMaxScale);
  out.rgba.assign(irradiance.size() * 4, 255);
  for (std::size_t i = 0; i < irradiance.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      out.rgba[4 * i + k] = static_cast<uint8_t>(std::lround(255.0f * EncodeGamma2(irradiance[i][k] / out.scale)));
    }
  }

  // Vertices: one per (chart, source vertex), with the lightmap uv of the texel grid.
  std::unordered_map<uint64_t, uint32_t> vertex_of;
  out.indices.resize(meshes.size());
  for (std::size_t mi = 0; mi < meshes.size(); ++mi) out.indices[mi].resize(meshes[mi].indices.size());
  for (std::size_t ci = 0; ci < charts.size(); ++ci) {
    const Chart& c = charts[ci];
    const std::vector<uint32_t>& idx = meshes[c.mesh].indices;
    for (int t : c.triangles) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t src = idx[3 * t + k];
        const uint64_t key = (static_cast<uint64_t>(ci) << 32) | src;
        auto [it, inserted] = vertex_of.try_emplace(key, static_cast<uint32_t>(out.vertices.size() / 10));
        if (inserted) {
          out.vertices.insert(out.vertices.end(), vertices8.begin() + 8 * static_cast<std::ptrdiff_t>(src),
                              vertices8.begin() + 8 * static_cast<std::ptrdiff_t>(src) + 8);
          const Eigen::Vector3f q = pos(src) - c.origin;
          const float fu = c.u_ext > 0 ? (q.dot(c.eu) - c.u_min) / c.u_ext * (c.w - 1) : 0.0f;
          const float fv = c.v_ext > 0 ? (q.dot(c.ev) - c.v_min) / c.v_ext * (c.h - 1) : 0.0f;
          out.vertices.push_back((c.x0 + 1.5f + fu) / atlas_w);
          out.vertices.push_back((c.y0 + 1.5f + fv) / atlas_h);
        }
        out.indices[c.mesh][3 * t + k] = it->second;
      }
    }
  }
  return out;
}

float SunVisibility(const ShadowMapView& map, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  const Eigen::Vector4f q = map.shadow_from_world * (p + n * map.normal_offset_m).homogeneous();
  const int size = map.size_px;
  const float r = std::clamp(q.z(), 0.0f, 1.0f);
  const float x = q.x() * static_cast<float>(size) - 0.5f, y = q.y() * static_cast<float>(size) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float ax = x - fx, ay = y - fy;
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  auto lit = [&](int xi, int yi) {
    xi = std::clamp(xi, 0, size - 1);
    yi = std::clamp(yi, 0, size - 1);
    return r <= map.depth[static_cast<std::size_t>(yi) * size + xi] ? 1.0f : 0.0f;
  };
  return (1.0f - ay) * ((1.0f - ax) * lit(x0, y0) + ax * lit(x0 + 1, y0)) +
         ay * ((1.0f - ax) * lit(x0, y0 + 1) + ax * lit(x0 + 1, y0 + 1));
}

void BakeSunVisibility(LightmapBake& bake, const ShadowMapView& map) {
  if (map.depth == nullptr || map.size_px < 1) throw std::invalid_argument("sun visibility: no shadow map");
  const std::size_t texels = bake.texel_position_world_m.size();
  if (bake.rgba.size() != 4 * texels || bake.texel_normal_world.size() != texels) {
    throw std::invalid_argument("sun visibility: the bake's texel arrays do not match its image");
  }
  for (std::size_t i = 0; i < texels; ++i) {
    const Eigen::Vector3f& n = bake.texel_normal_world[i];
    const float v = n.squaredNorm() > 0.0f ? SunVisibility(map, bake.texel_position_world_m[i], n) : 1.0f;
    bake.rgba[4 * i + 3] = static_cast<uint8_t>(std::lround(255.0f * v));
  }
}

std::vector<bool> MeshesReachedBySun(const LightmapBake& bake, std::size_t mesh_count) {
  std::vector<bool> reached(mesh_count, false);
  for (const LightmapBake::ChartRect& r : bake.chart_rects) {
    if (r.mesh < 0 || static_cast<std::size_t>(r.mesh) >= mesh_count || reached[r.mesh]) continue;
    for (int y = r.y0; y < r.y0 + r.height_px && !reached[r.mesh]; ++y) {
      for (int x = r.x0; x < r.x0 + r.width_px; ++x) {
        if (bake.rgba[4 * (static_cast<std::size_t>(y) * bake.width_px + x) + 3] > 0) {
          reached[r.mesh] = true;
          break;
        }
      }
    }
  }
  return reached;
}

}  // namespace simloc::render::internal
