#include "sim/scene/render_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <tuple>

#include "sim/common/ply.h"
#include "sim/world/walking_people.h"

namespace simloc::sim {
namespace {

using render::RenderMesh;

// Picture textures are stretched once over each face (posters, book rows, screens, signs, window views, ...);
// the others repeat every texture_scale_m.
bool IsPicture(TextureKind k) {
  switch (k) {
    case TextureKind::kPoster:
    case TextureKind::kBooks:
    case TextureKind::kBinders:
    case TextureKind::kWhiteboard:
    case TextureKind::kScreen:
    case TextureKind::kKeyboard:
    case TextureKind::kWindowView:
    case TextureKind::kSign:
    case TextureKind::kRadiator:
    case TextureKind::kWallPlate:
    case TextureKind::kNoticeBoard: return true;
    default: return false;
  }
}
bool IsPoster(const Material& m) { return IsPicture(m.texture); }

// Appends a quad (p0..p3 counter-clockwise seen from the side `n` points to).
void AddQuad(RenderMesh& mesh, const std::array<Eigen::Vector3d, 4>& p, const Eigen::Vector3d& n,
             const std::array<Eigen::Vector2d, 4>& uv) {
  const uint32_t base = static_cast<uint32_t>(mesh.positions_world_m.size());
  const bool flip = ((p[1] - p[0]).cross(p[2] - p[0])).dot(n) < 0;
  for (int i = 0; i < 4; ++i) {
    mesh.positions_world_m.push_back(p[i].cast<float>());
    mesh.normals_world.push_back(n.cast<float>());
    mesh.uvs.push_back(uv[i].cast<float>());
  }
  if (!flip) {
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
  } else {
    for (uint32_t i : {0u, 2u, 1u, 0u, 3u, 2u}) mesh.indices.push_back(base + i);
  }
}

void AddBox(RenderMesh& mesh, const Shape& s, const Material& mat) {
  const Eigen::Isometry3d& T = s.T_world_shape;
  const Eigen::Vector3d& h = s.half_extents_m;
  const double scale = std::max(mat.texture_scale_m, 1e-6);
  // Face axes (a, b): b is local z on the side faces so textures stand upright.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int a = axis == 0 ? 1 : 0;
      const int b = axis == 2 ? 1 : 2;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      Eigen::Vector3d ea = Eigen::Vector3d::Zero(), eb = Eigen::Vector3d::Zero();
      ea[a] = 1;
      eb[b] = 1;
      // Seen from outside, u must run to the viewer's right: flip it where (a, b, n) is left-handed.
      const bool mirror = ea.cross(eb).dot(n) < 0;
      std::array<Eigen::Vector3d, 4> p;
      std::array<Eigen::Vector2d, 4> uv;
      const double sa[4] = {-1, 1, 1, -1}, sb[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d local = n.cwiseProduct(h) + ea * (sa[k] * h[a]) + eb * (sb[k] * h[b]);
        p[k] = T * local;
        double u, v;
        if (IsPoster(mat)) {
          u = 0.5 * (sa[k] + 1.0);
          v = 0.5 * (1.0 - sb[k]);  // texture rows run top-down
        } else {
          u = (sa[k] + 1.0) * h[a] / scale;
          v = (1.0 - sb[k]) * h[b] / scale;
        }
        if (mirror) u = (IsPoster(mat) ? 1.0 : 2.0 * h[a] / scale) - u;
        uv[k] = {u, v};
      }
      AddQuad(mesh, p, T.linear() * n, uv);
    }
  }
}

// A surface of revolution about local z: profile points (radius, z) from bottom to top, each with the
// profile normal (nr, nz). Texture u runs around (metres of the widest circumference), v along the profile.
void AddRevolved(RenderMesh& mesh, const Eigen::Isometry3d& T, const std::vector<Eigen::Vector4d>& profile,
                 int segments, double scale, bool poster) {
  double max_r = 0;
  for (const auto& q : profile) max_r = std::max(max_r, q[0]);
  std::vector<double> arc(profile.size(), 0.0);
  for (std::size_t i = 1; i < profile.size(); ++i) {
    arc[i] = arc[i - 1] + std::hypot(profile[i][0] - profile[i - 1][0], profile[i][1] - profile[i - 1][1]);
  }
  const uint32_t base = static_cast<uint32_t>(mesh.positions_world_m.size());
  const int ring = segments + 1;  // duplicated seam column keeps u continuous
  for (std::size_t i = 0; i < profile.size(); ++i) {
    for (int k = 0; k <= segments; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / segments;
      const double c = std::cos(phi), s = std::sin(phi);
      const Eigen::Vector3d local(profile[i][0] * c, profile[i][0] * s, profile[i][1]);
      const Eigen::Vector3d n_local(profile[i][2] * c, profile[i][2] * s, profile[i][3]);
      mesh.positions_world_m.push_back((T * local).cast<float>());
      mesh.normals_world.push_back((T.linear() * n_local).normalized().cast<float>());
      const double u = poster ? static_cast<double>(k) / segments : 2.0 * std::numbers::pi * max_r * k / segments / scale;
      const double v = poster ? 1.0 - arc[i] / std::max(arc.back(), 1e-9) : (arc.back() - arc[i]) / scale;
      mesh.uvs.push_back(Eigen::Vector2f(static_cast<float>(u), static_cast<float>(v)));
    }
  }
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    for (int k = 0; k < segments; ++k) {
      const uint32_t a = base + static_cast<uint32_t>(i * ring + k), b = a + 1;
      const uint32_t c = a + ring, d = b + ring;
      // Counter-clockwise seen from outside: (a, b, d), (a, d, c) with phi increasing and z going up.
      for (uint32_t idx : {a, b, d, a, d, c}) mesh.indices.push_back(idx);
    }
  }
}

void AddRound(RenderMesh& mesh, const Shape& s, const Material& mat, int segments) {
  const double scale = std::max(mat.texture_scale_m, 1e-6);
  const double r = s.radius_m;
  std::vector<Eigen::Vector4d> profile;  // (radius, z, normal_r, normal_z)
  auto add_hemisphere = [&](double z0, bool top) {
    const int rings = std::max(4, segments / 4);
    for (int i = 0; i <= rings; ++i) {
      // Bottom hemisphere from the pole up to the equator, top one from the equator to the pole.
      const double t = top ? (static_cast<double>(i) / rings) * std::numbers::pi / 2
                           : -std::numbers::pi / 2 + (static_cast<double>(i) / rings) * std::numbers::pi / 2;
      profile.emplace_back(r * std::cos(t), z0 + r * std::sin(t), std::cos(t), std::sin(t));
    }
  };
  switch (s.kind) {
    case ShapeKind::kCylinder: {
      const double hh = s.half_height_m;
      // Caps as degenerate rings so one revolved surface covers everything; the rim is duplicated for hard
      // edges between cap and side.
      profile = {{0, -hh, 0, -1}, {r, -hh, 0, -1}, {r, -hh, 1, 0}, {r, hh, 1, 0}, {r, hh, 0, 1}, {0, hh, 0, 1}};
      break;
    }
    case ShapeKind::kSphere:
      add_hemisphere(0.0, false);
      profile.pop_back();
      add_hemisphere(0.0, true);
      break;
    case ShapeKind::kCapsule:
      add_hemisphere(-s.half_height_m, false);
      add_hemisphere(s.half_height_m, true);
      break;
    case ShapeKind::kBox: return;
  }
  // Revolving a point on the axis gives a degenerate fan; keep a tiny radius so normals stay defined.
  for (auto& q : profile) q[0] = std::max(q[0], 1e-9);
  AddRevolved(mesh, s.T_world_shape, profile, segments, scale, IsPoster(mat));
}

Eigen::Vector3d TerrainNormal(const Heightfield& t, double x, double y) {
  const double e = t.cell_m * 0.5;
  const double dzdx = (t.HeightAt(x + e, y) - t.HeightAt(x - e, y)) / (2 * e);
  const double dzdy = (t.HeightAt(x, y + e) - t.HeightAt(x, y - e)) / (2 * e);
  return Eigen::Vector3d(-dzdx, -dzdy, 1.0).normalized();
}

void AddTerrain(render::Scene& scene, const WorldDescription& world, const std::vector<int>& material_map,
                const RenderSceneParams& params) {
  const Heightfield& t = world.terrain;
  if (t.cols < 2 || t.rows < 2) return;
  const Material& mat = world.materials.at(t.material);
  const double scale = std::max(mat.texture_scale_m, 1e-6);
  const int chunk = std::max(1, params.terrain_chunk_cells);
  auto sample_normal = [&](int i, int j) {
    // Central differences over the samples (smooth shading; geometry is still the exact triangles).
    const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, t.cols - 1);
    const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, t.rows - 1);
    const double dzdx = (t.At(i1, j) - t.At(i0, j)) / ((i1 - i0) * t.cell_m);
    const double dzdy = (t.At(i, j1) - t.At(i, j0)) / ((j1 - j0) * t.cell_m);
    return Eigen::Vector3f(static_cast<float>(-dzdx), static_cast<float>(-dzdy), 1.0f).normalized();
  };
  // Sample ticks 0, step, 2 step, ... n (the last one always included) of a chunk side with n cells.
  auto ticks = [](int n, int step) {
    std::vector<int> out;
    for (int i = 0; i < n; i += step) out.push_back(i);
    out.push_back(n);
    return out;
  };
  for (int cj = 0; cj < t.rows - 1; cj += chunk) {
    for (int ci = 0; ci < t.cols - 1; ci += chunk) {
      const int ni = std::min(chunk, t.cols - 1 - ci), nj = std::min(chunk, t.rows - 1 - cj);
      RenderMesh mesh;
      mesh.material = material_map[t.material];
      for (int j = cj; j <= cj + nj; ++j) {
        for (int i = ci; i <= ci + ni; ++i) {
          const double x = t.origin_x_m + i * t.cell_m, y = t.origin_y_m + j * t.cell_m;
          mesh.positions_world_m.emplace_back(static_cast<float>(x), static_cast<float>(y), t.At(i, j));
          mesh.normals_world.push_back(sample_normal(i, j));
          mesh.uvs.emplace_back(static_cast<float>(x / scale), static_cast<float>(-y / scale));
        }
      }
      const uint32_t stride = static_cast<uint32_t>(ni + 1);
      auto vertex = [&](int i, int j) { return static_cast<uint32_t>(j) * stride + static_cast<uint32_t>(i); };
      // Skirt vertices: copies of the border samples, terrain_skirt_m lower.
      std::map<uint32_t, uint32_t> skirt_of;
      auto skirt = [&](uint32_t v) {
        auto it = skirt_of.find(v);
        if (it != skirt_of.end()) return it->second;
        const uint32_t s_index = static_cast<uint32_t>(mesh.positions_world_m.size());
        Eigen::Vector3f p = mesh.positions_world_m[v];
        p.z() -= static_cast<float>(params.terrain_skirt_m);
        mesh.positions_world_m.push_back(p);
        mesh.normals_world.push_back(mesh.normals_world[v]);
        mesh.uvs.push_back(mesh.uvs[v]);
        skirt_of.emplace(v, s_index);
        return s_index;
      };
      auto grid = [&](int step, std::vector<uint32_t>& out) {
        const std::vector<int> ti = ticks(ni, step), tj = ticks(nj, step);
        for (std::size_t b = 0; b + 1 < tj.size(); ++b) {
          for (std::size_t a = 0; a + 1 < ti.size(); ++a) {
            const uint32_t v00 = vertex(ti[a], tj[b]), v10 = vertex(ti[a + 1], tj[b]);
            const uint32_t v01 = vertex(ti[a], tj[b + 1]), v11 = vertex(ti[a + 1], tj[b + 1]);
            // Diagonal from (i, j) to (i + 1, j + 1), as world_description.h fixes it.
            for (uint32_t idx : {v00, v10, v11, v00, v11, v01}) out.push_back(idx);
          }
        }
        if (step == 1) return;  // the full-resolution mesh needs no skirts: it is the exact surface
        // Skirts along the four borders, both windings, hanging under the border edges.
        auto edge = [&](uint32_t a, uint32_t b) {
          const uint32_t sa = skirt(a), sb = skirt(b);
          for (uint32_t idx : {a, b, sb, a, sb, sa, a, sb, b, a, sa, sb}) out.push_back(idx);
        };
        for (std::size_t a = 0; a + 1 < ti.size(); ++a) {
          edge(vertex(ti[a], 0), vertex(ti[a + 1], 0));
          edge(vertex(ti[a], nj), vertex(ti[a + 1], nj));
        }
        for (std::size_t b = 0; b + 1 < tj.size(); ++b) {
          edge(vertex(0, tj[b]), vertex(0, tj[b + 1]));
          edge(vertex(ni, tj[b]), vertex(ni, tj[b + 1]));
        }
      };
      grid(1, mesh.indices);
      render::MeshLod lod1{params.terrain_lod1_distance_m, {}}, lod2{params.terrain_lod2_distance_m, {}};
      grid(2, lod1.indices);
      grid(4, lod2.indices);
      mesh.lods = {std::move(lod1), std::move(lod2)};
      scene.meshes.push_back(std::move(mesh));
    }
  }
}

void AddPath(RenderMesh& mesh, const WorldPath& path, const Heightfield& terrain, const Material& mat,
             const RenderSceneParams& params) {
  std::vector<Eigen::Vector2d> pts = path.points_m;
  if (pts.size() < 2) return;
  if (path.closed) pts.push_back(pts.front());
  const std::size_t n = pts.size();
  // Left offsets at each vertex, mitred so the strip keeps its width around bends.
  std::vector<Eigen::Vector2d> left(n);
  auto seg_left = [&](std::size_t k) {
    const Eigen::Vector2d d = (pts[k + 1] - pts[k]).normalized();
    return Eigen::Vector2d(-d.y(), d.x());
  };
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Vector2d a, b;
    if (k == 0) {
      a = path.closed ? seg_left(n - 2) : seg_left(0);
      b = seg_left(0);
    } else if (k == n - 1) {
      a = seg_left(n - 2);
      b = path.closed ? seg_left(0) : a;
    } else {
      a = seg_left(k - 1);
      b = seg_left(k);
    }
    Eigen::Vector2d m = a + b;
    if (m.norm() < 1e-6) m = b;
    m.normalize();
    const double cos_half = std::max(m.dot(b), 0.35);
    left[k] = m * (0.5 * path.width_m / cos_half);
  }
  const double scale = std::max(mat.texture_scale_m, 1e-6);
  const double step = std::max(0.05, std::min(params.path_sample_m, 0.5 * terrain.cell_m));
  constexpr int kAcross = 6;
  double along = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double len = (pts[k + 1] - pts[k]).norm();
    if (len < 1e-9) continue;
    const int steps = std::max(1, static_cast<int>(std::ceil(len / step)));
    const uint32_t base = static_cast<uint32_t>(mesh.positions_world_m.size());
    for (int s = 0; s <= steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      const Eigen::Vector2d c = pts[k] + f * (pts[k + 1] - pts[k]);
      const Eigen::Vector2d off = (1 - f) * left[k] + f * left[k + 1];
      for (int a = 0; a <= kAcross; ++a) {
        const double g = 2.0 * a / kAcross - 1.0;  // -1 right edge .. +1 left edge
        const Eigen::Vector2d p = c + g * off;
        const double z = terrain.cols >= 2 ? terrain.HeightAt(p.x(), p.y()) : 0.0;
        mesh.positions_world_m.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                            static_cast<float>(z + params.path_lift_m));
        const Eigen::Vector3d nrm = terrain.cols >= 2 ? TerrainNormal(terrain, p.x(), p.y()) : Eigen::Vector3d::UnitZ();
        mesh.normals_world.push_back(nrm.cast<float>());
        mesh.uvs.emplace_back(static_cast<float>((g + 1.0) * 0.5 * path.width_m / scale),
                              static_cast<float>((along + f * len) / scale));
      }
    }
    const uint32_t row = kAcross + 1;
    for (int s = 0; s < steps; ++s) {
      for (int a = 0; a < kAcross; ++a) {
        const uint32_t v00 = base + s * row + a, v01 = v00 + 1, v10 = v00 + row, v11 = v10 + 1;
        // Across index grows to the left and s forward: (v00, v01, v11) is counter-clockwise from above
        // only if left x forward points down; check and pick the winding that faces up.
        const Eigen::Vector3f e1 = mesh.positions_world_m[v01] - mesh.positions_world_m[v00];
        const Eigen::Vector3f e2 = mesh.positions_world_m[v11] - mesh.positions_world_m[v00];
        if (e1.cross(e2).z() >= 0) {
          for (uint32_t idx : {v00, v01, v11, v00, v11, v10}) mesh.indices.push_back(idx);
        } else {
          for (uint32_t idx : {v00, v11, v01, v00, v10, v11}) mesh.indices.push_back(idx);
        }
      }
    }
    along += len;
  }
}

float Specular(TextureKind kind) {
  switch (kind) {
    case TextureKind::kMetal: return 0.8f;
    case TextureKind::kTile: return 0.5f;
    case TextureKind::kWood: return 0.3f;
    case TextureKind::kPoster: return 0.25f;
    case TextureKind::kScreen: return 0.6f;
    case TextureKind::kWhiteboard: return 0.6f;
    case TextureKind::kWindowView: return 0.0f;
    case TextureKind::kPaintedWall: return 0.15f;
    case TextureKind::kRadiator: return 0.3f;
    case TextureKind::kWallPlate: return 0.3f;
    default: return 0.1f;
  }
}

}  // namespace

render::TextureKind RenderTextureKind(TextureKind kind) {
  switch (kind) {
    case TextureKind::kBrick: return render::TextureKind::kBrick;
    case TextureKind::kConcrete: return render::TextureKind::kConcrete;
    case TextureKind::kBark: return render::TextureKind::kBark;
    case TextureKind::kFoliage: return render::TextureKind::kFoliage;
    case TextureKind::kGrass: return render::TextureKind::kGrass;
    case TextureKind::kAsphalt: return render::TextureKind::kAsphalt;
    case TextureKind::kWood: return render::TextureKind::kWood;
    case TextureKind::kCarpet: return render::TextureKind::kCarpet;
    case TextureKind::kPaintedWall: return render::TextureKind::kPaintedWall;
    case TextureKind::kPoster: return render::TextureKind::kPoster;
    case TextureKind::kMetal: return render::TextureKind::kMetal;
    case TextureKind::kTile: return render::TextureKind::kTile;
    case TextureKind::kBooks: return render::TextureKind::kBooks;
    case TextureKind::kBinders: return render::TextureKind::kBinders;
    case TextureKind::kWhiteboard: return render::TextureKind::kWhiteboard;
    case TextureKind::kScreen: return render::TextureKind::kScreen;
    case TextureKind::kKeyboard: return render::TextureKind::kKeyboard;
    case TextureKind::kWindowView: return render::TextureKind::kWindowView;
    case TextureKind::kSign: return render::TextureKind::kSign;
    case TextureKind::kCarpetTiles: return render::TextureKind::kCarpetTiles;
    case TextureKind::kRadiator: return render::TextureKind::kRadiator;
    case TextureKind::kWallPlate: return render::TextureKind::kWallPlate;
    case TextureKind::kNoticeBoard: return render::TextureKind::kNoticeBoard;
    case TextureKind::kNone: break;
  }
  return render::TextureKind::kConcrete;
}

render::Scene BuildRenderScene(const WorldDescription& world, const RenderSceneParams& params) {
  render::Scene scene;
  std::vector<Material> materials = world.materials;
  if (materials.empty()) materials.emplace_back();
  // Materials and textures; identical (kind, seed) pairs share one texture.
  std::map<std::pair<int, uint32_t>, int> texture_cache;
  std::vector<int> material_map(materials.size());
  for (std::size_t m = 0; m < materials.size(); ++m) {
    const Material& src = materials[m];
    render::RenderMaterial rm;
    rm.roughness = static_cast<float>(std::clamp(src.roughness, 0.0, 1.0));
    rm.specular = Specular(src.texture);
    rm.emissive = src.emissive_rgb.cast<float>();
    rm.emissive_daylight = src.emissive_daylight;
    rm.casts_shadow = src.casts_shadow;
    if (src.texture == TextureKind::kNone) {
      rm.base_color = src.color_rgb.cast<float>();
    } else {
      const auto key = std::make_pair(static_cast<int>(src.texture), src.texture_seed);
      auto it = texture_cache.find(key);
      if (it == texture_cache.end()) {
        const int size = IsPicture(src.texture) ? params.poster_texture_px : params.texture_px;
        scene.textures.push_back(render::GenerateTexture(RenderTextureKind(src.texture), src.texture_seed, size));
        it = texture_cache.emplace(key, static_cast<int>(scene.textures.size()) - 1).first;
      }
      rm.texture = it->second;
      if (IsPicture(src.texture)) {
        rm.base_color = Eigen::Vector3f::Ones();  // a picture keeps its own colours
      } else {
        // color_rgb is the texture's mean tint: scale the natural texture so its mean becomes that colour.
        const Eigen::Vector3f mean = render::MeanLinearColor(scene.textures[rm.texture]).cwiseMax(1e-3f);
        rm.base_color = src.color_rgb.cast<float>().cwiseQuotient(mean);
      }
    }
    material_map[m] = static_cast<int>(scene.materials.size());
    scene.materials.push_back(rm);
  }
  auto material_of = [&](int m) { return std::clamp(m, 0, static_cast<int>(materials.size()) - 1); };

  AddTerrain(scene, world, material_map, params);

  // Shapes merged per (material, tile) so a few hundred draw calls cover a campus and culling still works.
  std::map<std::tuple<int, int, int>, RenderMesh> buckets;
  for (const Shape& s : world.shapes) {
    const int m = material_of(s.material);
    const Eigen::Vector3d c = s.T_world_shape.translation();
    const int tx = static_cast<int>(std::floor(c.x() / params.object_tile_m));
    const int ty = static_cast<int>(std::floor(c.y() / params.object_tile_m));
    RenderMesh& mesh = buckets[{m, tx, ty}];
    mesh.material = material_map[m];
    if (s.kind == ShapeKind::kBox) {
      AddBox(mesh, s, materials[m]);
    } else {
      AddRound(mesh, s, materials[m], std::max(6, params.round_segments));
    }
  }
  for (auto& [key, mesh] : buckets) {
    // The coarse level: the same boxes, round shapes with fewer segments, appended after the fine vertices.
    RenderMesh coarse;
    for (const Shape& s : world.shapes) {
      const int m = material_of(s.material);
      const Eigen::Vector3d c = s.T_world_shape.translation();
      if (m != std::get<0>(key) || static_cast<int>(std::floor(c.x() / params.object_tile_m)) != std::get<1>(key) ||
          static_cast<int>(std::floor(c.y() / params.object_tile_m)) != std::get<2>(key)) {
        continue;
      }
      if (s.kind == ShapeKind::kBox) {
        AddBox(coarse, s, materials[m]);
      } else {
        AddRound(coarse, s, materials[m], std::max(6, params.coarse_round_segments));
      }
    }
    if (coarse.indices.size() < mesh.indices.size()) {
      const uint32_t base = static_cast<uint32_t>(mesh.positions_world_m.size());
      mesh.positions_world_m.insert(mesh.positions_world_m.end(), coarse.positions_world_m.begin(),
                                    coarse.positions_world_m.end());
      mesh.normals_world.insert(mesh.normals_world.end(), coarse.normals_world.begin(), coarse.normals_world.end());
      mesh.uvs.insert(mesh.uvs.end(), coarse.uvs.begin(), coarse.uvs.end());
      render::MeshLod lod{params.shape_lod_distance_m, {}};
      lod.indices.reserve(coarse.indices.size());
      for (uint32_t idx : coarse.indices) lod.indices.push_back(base + idx);
      mesh.lods.push_back(std::move(lod));
    }
    scene.meshes.push_back(std::move(mesh));
  }

  for (const WorldPath& p : world.paths) {
    const int m = material_of(p.material);
    RenderMesh mesh;
    mesh.material = material_map[m];
    mesh.decal = true;
    AddPath(mesh, p, world.terrain, materials[m], params);
    if (!mesh.indices.empty()) scene.meshes.push_back(std::move(mesh));
  }

  // Walking people: one node per limb of each person (kPersonNodes), its parts tessellated in the person frame
  // at rest, one mesh per material; PeopleNodePoses moves them.
  for (std::size_t i = 0; i < world.people.size(); ++i) {
    const WalkingPerson& person = world.people[i];
    std::map<std::pair<int, int>, RenderMesh> parts;  // (limb, material)
    for (const WalkingPerson::Part& part : person.body) {
      const int m = material_of(part.shape.material);
      const int node = static_cast<int>(i) * kPersonNodes + static_cast<int>(part.limb);
      RenderMesh& mesh = parts[{node, m}];
      mesh.material = material_map[m];
      mesh.node = node;
      if (part.shape.kind == ShapeKind::kBox) {
        AddBox(mesh, part.shape, materials[m]);
      } else {
        AddRound(mesh, part.shape, materials[m], std::max(6, params.round_segments / 2));
      }
    }
    for (auto& [key, mesh] : parts) scene.meshes.push_back(std::move(mesh));
  }
  scene.node_poses_world = PeopleNodePoses(world, 0.0);
  return scene;
}

std::vector<Eigen::Isometry3d> PeopleNodePoses(const WorldDescription& world, double t_s) {
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(world.people.size() * kPersonNodes);
  for (const WalkingPerson& person : world.people) {
    const PersonState state = PersonStateAt(person, world.terrain, t_s);
    for (int limb = 0; limb < kPersonNodes; ++limb) {
      poses.push_back(state.T_world_person *
                      T_person_limb(person, static_cast<WalkingPerson::Limb>(limb), state.gait_phase_rad));
    }
  }
  return poses;
}

render::Lighting RenderLightingFromWorld(const Lighting& l) {
  render::Lighting out;
  out.sun_direction_world = l.sun_direction.normalized().cast<float>();
  out.sun_color = l.sun_color.cast<float>();
  out.ambient = l.ambient.cast<float>();
  out.sky_zenith = l.sky_zenith.cast<float>();
  out.sky_horizon = l.sky_horizon.cast<float>();
  const float level = static_cast<float>(std::clamp(l.lamp_level, 0.0, 1.0));
  out.lamp_emission = level;
  if (level > 0.0f) {
    for (const Lamp& lamp : l.lamps) {
      render::PointLight p;
      p.position_world_m = lamp.position_m.cast<float>();
      p.color = (lamp.color * level).cast<float>();
      p.range_m = static_cast<float>(lamp.range_m);
      p.direction_world = lamp.direction.cast<float>();
      p.spread = static_cast<float>(lamp.spread);
      if (!lamp.bounds.isEmpty()) p.bounds_world = lamp.bounds.cast<float>();
      out.lights.push_back(p);
    }
  }
  return out;
}

render::Lighting BadRenderLighting(const Lighting& l) {
  render::Lighting out = RenderLightingFromWorld(l);
  // The lamps are off (no light, no glowing panels). Keep the sun's azimuth, drop it to about 12 degrees
  // elevation: long hard shadows, grazing light (indoors: low sun through the windows).
  out.lights.clear();
  out.lamp_emission = 0.0f;
  Eigen::Vector2d horizontal = l.sun_direction.head<2>();
  if (horizontal.norm() < 1e-6) horizontal = Eigen::Vector2d(-1.0, 0.0);
  horizontal.normalize();
  const double elevation = 12.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d dir(horizontal.x() * std::cos(elevation), horizontal.y() * std::cos(elevation),
                            -std::sin(elevation));
  out.sun_direction_world = dir.cast<float>();
  out.sun_color = Eigen::Vector3f(0.85f, 0.55f, 0.3f);
  out.ambient = Eigen::Vector3f(0.035f, 0.035f, 0.05f);
  out.sky_zenith = Eigen::Vector3f(0.08f, 0.1f, 0.22f);
  out.sky_horizon = Eigen::Vector3f(0.55f, 0.35f, 0.25f);
  out.haze_per_m = 0.004f;
  return out;
}

void ExportScenePly(const render::Scene& scene, const std::filesystem::path& file) {
  // Per-material display colour: the tinted mean of its texture, or its flat colour.
  std::vector<std::array<uint8_t, 3>> colors;
  for (const render::RenderMaterial& m : scene.materials) {
    Eigen::Vector3f linear = m.base_color;
    if (m.texture >= 0) linear = linear.cwiseProduct(render::MeanLinearColor(scene.textures[m.texture]));
    std::array<uint8_t, 3> c;
    for (int k = 0; k < 3; ++k) {
      const float v = std::clamp(linear[k], 0.0f, 1.0f);
      const float srgb = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
      c[k] = static_cast<uint8_t>(std::lround(srgb * 255.0f));
    }
    colors.push_back(c);
  }
  PlyMesh mesh;
  mesh.comment = "simloc world mesh, world frame (ENU), metres";
  mesh.with_colors = true;
  mesh.with_faces = true;
  uint32_t base = 0;
  for (const RenderMesh& m : scene.meshes) {
    if (m.node >= 0) continue;  // movable (walking people): not part of the world's fixed mesh
    const auto& c = colors.at(m.material);
    mesh.vertices_m.insert(mesh.vertices_m.end(), m.positions_world_m.begin(), m.positions_world_m.end());
    mesh.colors.insert(mesh.colors.end(), m.positions_world_m.size(), c);
    for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
      mesh.faces.push_back({base + m.indices[i], base + m.indices[i + 1], base + m.indices[i + 2]});
    }
    base += static_cast<uint32_t>(m.positions_world_m.size());
  }
  WritePly(file, mesh, "--out");
}

}  // namespace simloc::sim
