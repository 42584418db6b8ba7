// Lamp lightmap: the lamps' diffuse light (PointLight) is the same from every viewpoint, so it is baked once per
// lighting setup into a texture atlas that the scene shader samples once per pixel, instead of looping over the
// lamps for every pixel of every frame (on llvmpipe that loop was about half of the office frame).
//
// Charting: the triangles of each mesh that share vertices, a plane and flat vertex normals (the faces of
// boxes) form one chart; every other triangle (smooth, curved surfaces) is a chart of its own. Each chart is
// mapped orthographically onto its plane at a texel spacing of at most 1 / texels_per_m, with texel centres on
// the chart's bounding rectangle (edges sample texel centres, so bilinear filtering stays inside the chart) and
// a one-texel border of extrapolated values. Vertices shared by two charts are duplicated: positions are copied
// bit for bit, so depth and coverage stay exactly those of the unbaked mesh.
//
// The sun's shadow map is static too (movable meshes cast no sun shadow), so the sun's visibility (the shadow
// map's filtered lookup, 0 in shadow .. 1 lit) is baked into the atlas's alpha channel as well, once per sun
// direction (BakeSunVisibility); the shader then multiplies the per-pixel sun terms by it instead of looking the
// shadow map up per pixel.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "render/renderer.h"

namespace simloc::render::internal {

// The diffuse irradiance (linear RGB, to be multiplied by the albedo) that the lamps in `mask` (bit i: lights[i])
// give a surface point p with unit normal n: what the scene shader adds per lamp, i.e. colour times the
// inverse-square falloff (distance clamped to >= 0.2 m) times the range window (1 - (d^2/range^2)^2)^2 times the
// lobe, inside the lamp's box (5 cm of slack), times max(n.l, 0).
Eigen::Vector3f LampIrradiance(const std::vector<PointLight>& lights, uint32_t mask, const Eigen::Vector3f& p_world_m,
                               const Eigen::Vector3f& n_world);

// One mesh to bake: its triangles as indices into the shared vertex array, lit by the lamps of lamp_mask.
struct LightmapMeshInput {
  std::vector<uint32_t> indices;
  uint32_t lamp_mask = 0;
};

struct LightmapBake {
  // kFloatsPerVertex floats per vertex: the 8 of the source vertex (position, normal, uv), then the lightmap uv.
  static constexpr int kFloatsPerVertex = 10;
  std::vector<float> vertices;
  std::vector<std::vector<uint32_t>> indices;  // per input mesh, same triangles in the same order
  int width_px = 0, height_px = 0;
  // sqrt(irradiance / scale) (gamma 2; the texture is GL_RGBA8, filtered on these encoded values, and the
  // shader squares the sample: DecodeLightmapSample); alpha 255. llvmpipe's sRGB sampling, which would filter in
  // linear light, cost about 4 % of the office frame.
  std::vector<uint8_t> rgba;
  float scale = 1.0f;  // irradiance = sampled value * scale; irradiance above it is clipped
  int charts = 0;
  float texels_per_m = 0.0f;  // the density used (lowered when the atlas would exceed max_texels)
  // Every texel's centre on its chart's plane and its normal (zero in the gaps between charts), row-major like
  // rgba: what BakeSunVisibility looks the shadow map up for.
  std::vector<Eigen::Vector3f> texel_position_world_m, texel_normal_world;
  // Each chart's texels, border included (what bilinear filtering of the chart's uvs can reach), and its mesh.
  struct ChartRect {
    int mesh = 0;
    int x0 = 0, y0 = 0, width_px = 0, height_px = 0;
  };
  std::vector<ChartRect> chart_rects;
};

// The sun's shadow map as the renderer holds it: depth per texel (row 0 at t = 0), its clip-to-texture matrix
// (texture s, t, depth r in [0, 1]) and the normal offset the scene shader looks the map up from.
struct ShadowMapView {
  const float* depth = nullptr;
  int size_px = 0;
  Eigen::Matrix4f shadow_from_world = Eigen::Matrix4f::Identity();
  float normal_offset_m = 0.0f;
};

// The scene shader's texture(u_shadow_map, s) for a surface point p with unit normal n: s = shadow_from_world *
// (p + n * normal_offset_m); the depth comparison r <= D of the 2 x 2 texels around s (clamped to the edge),
// bilinearly weighted, as GL_LINEAR filtering with GL_COMPARE_REF_TO_TEXTURE and GL_LEQUAL does.
float SunVisibility(const ShadowMapView& map, const Eigen::Vector3f& p_world_m, const Eigen::Vector3f& n_world);

// Writes SunVisibility at every texel (texel_position_world_m, texel_normal_world) into bake.rgba's alpha,
// 0..255 (linear: GL does not sRGB-decode alpha).
void BakeSunVisibility(LightmapBake& bake, const ShadowMapView& map);

// Per input mesh: whether any texel its charts can sample has a sun visibility (alpha) above 0. A mesh without
// one gets exactly no sunlight from the lightmap, so the renderer draws it without the sun's terms.
std::vector<bool> MeshesReachedBySun(const LightmapBake& bake, std::size_t mesh_count);

// vertices8: 8 floats per vertex (position, normal, uv) as in the renderer's vertex buffer.
// Throws std::invalid_argument for an index out of range.
LightmapBake BakeLampLightmap(const std::vector<float>& vertices8, const std::vector<LightmapMeshInput>& meshes,
                              const std::vector<PointLight>& lights, float texels_per_m = 16.0f,
                              std::size_t max_texels = std::size_t{4096} * 4096);

// The irradiance the scene shader takes from a filtered lightmap sample (rgb, 0..1): sample^2 * scale.
float DecodeLightmapSample(float sample, float scale);

}  // namespace simloc::render::internal
