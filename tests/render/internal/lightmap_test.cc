#include "render/internal/lightmap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace simloc::render::internal {
namespace {

// Appends a vertex (position, normal, uv 0) to an 8-float vertex array.
void AddVertex(std::vector<float>& v, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  v.insert(v.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), 0.0f, 0.0f});
}

// A square z = 0 of half side `half` as two triangles (4 vertices), normal +z.
LightmapMeshInput AddFloor(std::vector<float>& v, float half) {
  const uint32_t base = static_cast<uint32_t>(v.size() / 8);
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  AddVertex(v, {-half, -half, 0}, up);
  AddVertex(v, {half, -half, 0}, up);
  AddVertex(v, {half, half, 0}, up);
  AddVertex(v, {-half, half, 0}, up);
  LightmapMeshInput m;
  m.indices = {base, base + 1, base + 2, base, base + 2, base + 3};
  m.lamp_mask = 1;
  return m;
}

PointLight OmniLamp(const Eigen::Vector3f& p, float color, float range_m) {
  PointLight l;
  l.position_world_m = p;
  l.color = Eigen::Vector3f::Constant(color);
  l.spread = 0.0f;
  l.range_m = range_m;
  return l;
}

// The irradiance the GPU reconstructs at atlas coordinates (s, t) in [0, 1]: bilinear filtering of the encoded
// texels (GL_LINEAR on the GL_RGBA8 atlas), then the shader's decoding (DecodeLightmapSample), channel c.
float SampleBilinear(const LightmapBake& bake, float s, float t, int c) {
  const float x = s * bake.width_px - 0.5f, y = t * bake.height_px - 0.5f;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float fx = x - x0, fy = y - y0;
  auto texel = [&](int xi, int yi) {
    xi = std::clamp(xi, 0, bake.width_px - 1);
    yi = std::clamp(yi, 0, bake.height_px - 1);
    return bake.rgba[4 * (static_cast<std::size_t>(yi) * bake.width_px + xi) + c] / 255.0f;
  };
  const float sample = (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
                       fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
  return DecodeLightmapSample(sample, bake.scale);
}

TEST(LampIrradianceTest, MatchesTheInverseSquareCosineLaw) {
  // Lamp 1.5 m over the plane, point 1 m to the side: d^2 = 3.25, cos = 1.5 / d, window (1 - (d^2/r^2)^2)^2.
  const std::vector<PointLight> lights = {OmniLamp({0, 0, 1.5f}, 2.0f, 6.0f)};
  const float d2 = 3.25f, x = d2 / 36.0f;
  const float expected = 2.0f * (1.5f / std::sqrt(d2)) / d2 * (1 - x * x) * (1 - x * x);
  EXPECT_NEAR(LampIrradiance(lights, 1u, {1, 0, 0}, {0, 0, 1}).x(), expected, 1e-5f);
  EXPECT_EQ(LampIrradiance(lights, 0u, {1, 0, 0}, {0, 0, 1}).x(), 0.0f);   // not in the mask
  EXPECT_EQ(LampIrradiance(lights, 1u, {1, 0, 0}, {0, 0, -1}).x(), 0.0f);  // facing away
  EXPECT_EQ(LampIrradiance(lights, 1u, {7, 0, 0}, {0, 0, 1}).x(), 0.0f);   // out of range
  std::vector<PointLight> boxed = lights;
  boxed[0].bounds_world = Eigen::AlignedBox3f(Eigen::Vector3f(-5, -5, -1), Eigen::Vector3f(0.5f, 5, 5));
  EXPECT_EQ(LampIrradiance(boxed, 1u, {1, 0, 0}, {0, 0, 1}).x(), 0.0f);  // outside the lamp's room
  EXPECT_GT(LampIrradiance(boxed, 1u, {0.54f, 0, 0}, {0, 0, 1}).x(), 0.0f);  // inside its 5 cm slack
  // A downward panel (spread 1): the lobe is the cosine from the panel's axis, here 1.5 / d again.
  std::vector<PointLight> panel = lights;
  panel[0].spread = 1.0f;
  EXPECT_NEAR(LampIrradiance(panel, 1u, {1, 0, 0}, {0, 0, 1}).x(), expected * 1.5f / std::sqrt(d2), 1e-5f);
}

TEST(LampLightmapTest, BakedPlaneMatchesTheAnalyticIrradiance) {
  std::vector<float> vertices;
  const std::vector<LightmapMeshInput> meshes = {AddFloor(vertices, 3.0f)};
  const std::vector<PointLight> lights = {OmniLamp({0.3f, -0.2f, 1.2f}, 1.5f, 8.0f)};
  const LightmapBake bake = BakeLampLightmap(vertices, meshes, lights, 16.0f);
  EXPECT_EQ(bake.charts, 1);  // the two triangles share vertices and a plane
  ASSERT_EQ(bake.indices.size(), 1u);
  ASSERT_EQ(bake.vertices.size(), 4u * LightmapBake::kFloatsPerVertex);
  // The floor's lightmap uv is affine in x, y: interpolate it as the rasteriser does, over triangle 0 / 1.
  auto uv_at = [&](float x, float y) {
    // Corners 0 (-3,-3), 1 (3,-3), 3 (-3,3) span the square affinely (the four uvs form a parallelogram).
    auto uv = [&](int k) {
      const uint32_t v = bake.indices[0][k == 0 ? 0 : (k == 1 ? 1 : 5)];
      return Eigen::Vector2f(bake.vertices[10 * v + 8], bake.vertices[10 * v + 9]);
    };
    const float a = (x + 3.0f) / 6.0f, b = (y + 3.0f) / 6.0f;
    return Eigen::Vector2f(uv(0) + (uv(1) - uv(0)) * a + (uv(2) - uv(0)) * b);
  };
  double worst_rel = 0;
  for (float x = -2.9f; x <= 2.9f; x += 0.37f) {
    for (float y = -2.9f; y <= 2.9f; y += 0.41f) {
      const float exact = LampIrradiance(lights, 1u, {x, y, 0}, {0, 0, 1}).x();
      const Eigen::Vector2f st = uv_at(x, y);
      const float baked = SampleBilinear(bake, st.x(), st.y(), 0);
      worst_rel = std::max(worst_rel, std::abs(baked - exact) / static_cast<double>(exact));
    }
  }
  // Bilinear interpolation of 1/d^3 at 1/16 m (< 0.5 %) plus 8-bit gamma-2 storage (half a step is 1.8 % of the
  // value at 1/20 of the scale, less above): within 2 % everywhere.
  EXPECT_LT(worst_rel, 0.02);
}

TEST(LampLightmapTest, CopiesPositionsExactlyAndSplitsOnlyBetweenCharts) {
  std::vector<float> vertices;
  std::vector<LightmapMeshInput> meshes = {AddFloor(vertices, 1.0f)};
  // A curved strip: two triangles sharing an edge whose vertex normals differ (smooth shading): two charts, the
  // shared vertices duplicated once each.
  const uint32_t base = static_cast<uint32_t>(vertices.size() / 8);
  AddVertex(vertices, {0, 0, 1.0f}, Eigen::Vector3f(-0.3f, 0, 1).normalized());
  AddVertex(vertices, {1, 0, 1.1f}, Eigen::Vector3f(0.3f, 0, 1).normalized());
  AddVertex(vertices, {1, 1, 1.1f}, Eigen::Vector3f(0.3f, 0, 1).normalized());
  AddVertex(vertices, {0, 1, 1.0f}, Eigen::Vector3f(-0.3f, 0, 1).normalized());
  LightmapMeshInput strip;
  strip.indices = {base, base + 1, base + 2, base, base + 2, base + 3};
  strip.lamp_mask = 1;
  meshes.push_back(strip);
  const LightmapBake bake = BakeLampLightmap(vertices, meshes, {OmniLamp({0, 0, 3}, 1.0f, 8.0f)}, 16.0f);
  EXPECT_EQ(bake.charts, 3);
  EXPECT_EQ(bake.vertices.size() / LightmapBake::kFloatsPerVertex, 4u + 6u);
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    ASSERT_EQ(bake.indices[m].size(), meshes[m].indices.size());
    for (std::size_t k = 0; k < meshes[m].indices.size(); ++k) {
      const uint32_t src = meshes[m].indices[k], dst = bake.indices[m][k];
      for (int f = 0; f < 8; ++f) EXPECT_EQ(bake.vertices[10 * dst + f], vertices[8 * src + f]);
      const float s = bake.vertices[10 * dst + 8], t = bake.vertices[10 * dst + 9];
      EXPECT_GT(s, 0.0f);
      EXPECT_LT(s, 1.0f);
      EXPECT_GT(t, 0.0f);
      EXPECT_LT(t, 1.0f);
    }
  }
  // The curved strip's triangles use distinct copies of their shared corners.
  std::set<uint32_t> first(bake.indices[1].begin(), bake.indices[1].begin() + 3);
  for (int k = 3; k < 6; ++k) EXPECT_EQ(first.count(bake.indices[1][k]), 0u);
}

TEST(LampLightmapTest, LowersTheDensityToFitTheTexelBudget) {
  std::vector<float> vertices;
  const std::vector<LightmapMeshInput> meshes = {AddFloor(vertices, 50.0f)};  // 100 m: 1601^2 texels at 16/m
  const LightmapBake bake = BakeLampLightmap(vertices, meshes, {OmniLamp({0, 0, 3}, 1.0f, 8.0f)}, 16.0f, 512 * 512);
  EXPECT_LE(static_cast<std::size_t>(bake.width_px) * bake.height_px, 512u * 512u);
  EXPECT_LT(bake.texels_per_m, 5.2f);
}

// A 4 x 4 shadow map over [0, 1]^2 x [0, 1] (texture = world x, y, depth = world z), depth 0.5 in the left half
// (x < 0.5: an occluder), 1 (nothing) in the right half.
struct TestShadowMap {
  std::vector<float> depth = std::vector<float>(16, 1.0f);
  ShadowMapView view;
  TestShadowMap() {
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 2; ++x) depth[4 * y + x] = 0.5f;
    }
    view.depth = depth.data();
    view.size_px = 4;
  }
};

TEST(SunVisibilityTest, FiltersTheDepthComparisonBilinearly) {
  TestShadowMap map;
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  EXPECT_EQ(SunVisibility(map.view, {0.1f, 0.5f, 0.8f}, up), 0.0f);  // behind the occluder
  EXPECT_EQ(SunVisibility(map.view, {0.1f, 0.5f, 0.4f}, up), 1.0f);  // in front of it
  EXPECT_EQ(SunVisibility(map.view, {0.9f, 0.5f, 0.8f}, up), 1.0f);  // nothing above
  // Texel centres at 0.125 + k / 4: x = 0.5 lies halfway between the occluded texel 1 and the free texel 2.
  EXPECT_NEAR(SunVisibility(map.view, {0.5f, 0.5f, 0.8f}, up), 0.5f, 1e-6f);
  EXPECT_NEAR(SunVisibility(map.view, {0.5625f, 0.5f, 0.8f}, up), 0.75f, 1e-6f);
  // Clamped to the edge outside the map.
  EXPECT_EQ(SunVisibility(map.view, {-3.0f, 0.5f, 0.8f}, up), 0.0f);
  EXPECT_EQ(SunVisibility(map.view, {3.0f, 0.5f, 0.8f}, up), 1.0f);
  // The normal offset moves the lookup point: 0.35 m along +x from 0.3 reaches the free half's texel centre.
  map.view.normal_offset_m = 0.325f;
  EXPECT_EQ(SunVisibility(map.view, {0.3f, 0.5f, 0.8f}, Eigen::Vector3f::UnitX()), 1.0f);
}

TEST(SunVisibilityTest, BakesIntoTheAlphaOfEveryChartTexel) {
  std::vector<float> vertices;
  const std::vector<LightmapMeshInput> meshes = {AddFloor(vertices, 0.5f)};
  for (std::size_t v = 0; v < vertices.size(); v += 8) {  // the floor [0, 1]^2 at height 0.8
    vertices[v] += 0.5f;
    vertices[v + 1] += 0.5f;
    vertices[v + 2] = 0.8f;
  }
  LightmapBake bake = BakeLampLightmap(vertices, meshes, {OmniLamp({0.5f, 0.5f, 2}, 1.0f, 8.0f)}, 16.0f);
  const std::vector<uint8_t> rgb_before = bake.rgba;
  TestShadowMap map;
  BakeSunVisibility(bake, map.view);
  int shadowed = 0, lit = 0;
  for (std::size_t i = 0; i < bake.texel_position_world_m.size(); ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(bake.rgba[4 * i + c], rgb_before[4 * i + c]);  // lamp light untouched
    if (bake.texel_normal_world[i].squaredNorm() == 0.0f) continue;
    const Eigen::Vector3f& p = bake.texel_position_world_m[i];
    const int expected = static_cast<int>(std::lround(255.0f * SunVisibility(map.view, p, Eigen::Vector3f::UnitZ())));
    EXPECT_EQ(bake.rgba[4 * i + 3], expected);
    if (p.x() < 0.3f) shadowed += bake.rgba[4 * i + 3] == 0;
    if (p.x() > 0.7f) lit += bake.rgba[4 * i + 3] == 255;
  }
  EXPECT_GT(shadowed, 50);
  EXPECT_GT(lit, 50);
  EXPECT_EQ(MeshesReachedBySun(bake, 1), std::vector<bool>{true});
  // Everything behind an occluder: no texel of the floor sees the sun.
  std::fill(map.depth.begin(), map.depth.end(), 0.1f);
  BakeSunVisibility(bake, map.view);
  EXPECT_EQ(MeshesReachedBySun(bake, 1), std::vector<bool>{false});
  map.view.depth = nullptr;
  EXPECT_THROW(BakeSunVisibility(bake, map.view), std::invalid_argument);
}

TEST(LampLightmapTest, RejectsBadIndices) {
  std::vector<float> vertices;
  std::vector<LightmapMeshInput> meshes = {AddFloor(vertices, 1.0f)};
  meshes[0].indices[2] = 99;
  EXPECT_THROW(BakeLampLightmap(vertices, meshes, {}, 16.0f), std::invalid_argument);
  meshes[0].indices.pop_back();
  EXPECT_THROW(BakeLampLightmap(vertices, meshes, {}, 16.0f), std::invalid_argument);
}

}  // namespace
}  // namespace simloc::render::internal
