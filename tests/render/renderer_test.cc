// Renderer: geometry lands where the pinhole model predicts, depth is metric z, and output is deterministic.
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace simloc::render {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;

// An axis-aligned box as 12 outward-facing CCW triangles.
RenderMesh MakeBox(const Eigen::Vector3f& center, const Eigen::Vector3f& half, int material) {
  RenderMesh mesh;
  mesh.material = material;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      Eigen::Vector3f ua = Eigen::Vector3f::Zero(), ub = Eigen::Vector3f::Zero();
      ua[a] = half[a];
      ub[b] = half[b];
      if (sign < 0) std::swap(ua, ub);  // keep CCW seen from outside
      const Eigen::Vector3f c = center + n.cwiseProduct(half);
      const uint32_t base = static_cast<uint32_t>(mesh.positions_world_m.size());
      const std::array<Eigen::Vector3f, 4> corners = {c - ua - ub, c + ua - ub, c + ua + ub, c - ua + ub};
      for (const Eigen::Vector3f& p : corners) {
        mesh.positions_world_m.push_back(p);
        mesh.normals_world.push_back(n);
        mesh.uvs.push_back(Eigen::Vector2f::Zero());
      }
      for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
    }
  }
  return mesh;
}

CameraModel TestCamera() {
  CameraModel cam;
  cam.width_px = kWidth;
  cam.height_px = kHeight;
  cam.fx_px = 100.0;
  cam.fy_px = 100.0;
  cam.cx_px = 79.5;
  cam.cy_px = 59.5;
  return cam;
}

// Optical frame looking along world +x from the origin at height 1 m (z forward = world x, x right = -y).
Eigen::Isometry3d CameraLookingAlongX(const Eigen::Vector3d& position) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T.translation() = position;
  return T;
}

class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = MakeOsmesaRenderer({kWidth, kHeight, 2, 512}).release(); }
  static void TearDownTestSuite() { delete renderer_; }
  static Renderer* renderer_;
};
Renderer* RendererTest::renderer_ = nullptr;

TEST_F(RendererTest, SmallBoxAppearsAtProjectedPixel) {
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(1.0f, 0.0f, 0.0f), -1, 1.0f, 0.0f});
  const Eigen::Vector3f center(6.0f, 0.8f, 1.4f);
  scene.meshes.push_back(MakeBox(center, Eigen::Vector3f::Constant(0.05f), 0));
  renderer_->SetScene(scene);
  Lighting light;
  light.shadows = false;
  light.haze_per_m = 0.0f;
  renderer_->SetLighting(light);
  const CameraModel cam = TestCamera();
  const Eigen::Isometry3d T_world_camera = CameraLookingAlongX({0, 0, 1});
  const RenderOutput out = renderer_->Render(cam, T_world_camera);
  ASSERT_EQ(out.rgb.size(), static_cast<std::size_t>(kWidth * kHeight * 3));

  // Predicted pixel from the pinhole model.
  const Eigen::Vector3d p_cam = T_world_camera.inverse() * center.cast<double>();
  const double u = cam.fx_px * p_cam.x() / p_cam.z() + cam.cx_px;
  const double v = cam.fy_px * p_cam.y() / p_cam.z() + cam.cy_px;
  // Centroid of the red pixels.
  double su = 0, sv = 0;
  int count = 0;
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      const uint8_t* px = &out.rgb[(r * kWidth + c) * 3];
      if (px[0] > 60 && px[1] < 30 && px[2] < 30) {
        su += c;
        sv += r;
        ++count;
      }
    }
  }
  ASSERT_GT(count, 0);
  EXPECT_NEAR(su / count, u, 0.6);
  EXPECT_NEAR(sv / count, v, 0.6);
  // The box is left of the optical axis (world +y) and above it (world +z): u < cx and v < cy.
  EXPECT_LT(u, cam.cx_px);
  EXPECT_LT(v, cam.cy_px);
  // Depth at the predicted pixel is the z of the box's front face.
  const int pc = static_cast<int>(std::lround(u)), pr = static_cast<int>(std::lround(v));
  EXPECT_NEAR(out.depth_m[pr * kWidth + pc], 6.0 - 0.05, 1e-3);
  // Sky is depth 0 and not black.
  EXPECT_EQ(out.depth_m[0], 0.0f);
  EXPECT_GT(out.rgb[2], 100);
}

TEST_F(RendererTest, DepthOfFrontoParallelPlane) {
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(0.5f, 0.5f, 0.5f), -1, 0.9f, 0.1f});
  constexpr float kDistance = 10.0f;
  scene.meshes.push_back(MakeBox({kDistance + 0.5f, 0.0f, 1.0f}, {0.5f, 50.0f, 50.0f}, 0));
  renderer_->SetScene(scene);
  const RenderOutput out = renderer_->Render(TestCamera(), CameraLookingAlongX({0, 0, 1}));
  for (float d : out.depth_m) ASSERT_NEAR(d, kDistance, 1e-4);
}

TEST_F(RendererTest, ObliquePlaneDepthMatchesRayIntersection) {
  // Ground plane z = 0 seen from 1 m height, tilted camera: z-depth of pixel (u, v) from the ray.
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(0.4f, 0.6f, 0.3f), -1, 0.9f, 0.1f});
  scene.meshes.push_back(MakeBox({0.0f, 0.0f, -0.5f}, {100.0f, 100.0f, 0.5f}, 0));
  renderer_->SetScene(scene);
  const CameraModel cam = TestCamera();
  Eigen::Isometry3d T = CameraLookingAlongX({0, 0, 1});
  T.linear() = T.linear() * Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();  // look down
  const RenderOutput out = renderer_->Render(cam, T);
  int checked = 0;
  for (int r = 0; r < kHeight; r += 7) {
    for (int c = 0; c < kWidth; c += 7) {
      const Eigen::Vector3d ray_cam((c - cam.cx_px) / cam.fx_px, (r - cam.cy_px) / cam.fy_px, 1.0);
      const Eigen::Vector3d ray_world = T.linear() * ray_cam;
      const float d = out.depth_m[r * kWidth + c];
      if (ray_world.z() >= -1e-3) {
        EXPECT_EQ(d, 0.0f) << r << "," << c;
        continue;
      }
      const double s = -T.translation().z() / ray_world.z();  // ray_cam has z = 1, so s is the z-depth
      if (s > 100.0) continue;
      EXPECT_NEAR(d, s, 2e-4 * s * s + 1e-3) << r << "," << c;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST_F(RendererTest, SameSceneTwiceGivesIdenticalBytes) {
  Scene scene;
  TextureImage tex;
  tex.width_px = tex.height_px = 8;
  for (int i = 0; i < 64; ++i) {
    for (int k = 0; k < 3; ++k) tex.rgb.push_back(static_cast<uint8_t>((i * 37 + k * 91) % 256));
  }
  scene.textures.push_back(tex);
  scene.materials.push_back({Eigen::Vector3f(1.0f, 1.0f, 1.0f), 0, 0.3f, 0.5f});
  scene.meshes.push_back(MakeBox({5.0f, 0.0f, 1.0f}, {1.0f, 1.0f, 1.0f}, 0));
  scene.meshes.push_back(MakeBox({0.0f, 0.0f, -0.5f}, {30.0f, 30.0f, 0.5f}, 0));
  Lighting light;
  light.shadows = true;
  auto render_once = [&] {
    auto r = MakeOsmesaRenderer({kWidth, kHeight, 2, 512});
    r->SetScene(scene);
    r->SetLighting(light);
    return r->Render(TestCamera(), CameraLookingAlongX({0, 0.3, 1.2}));
  };
  const RenderOutput a = render_once();
  const RenderOutput b = render_once();
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth_m, b.depth_m);
}

// After a frame without sky the renderer leaves the sky pass out of the next frame and draws it only when the
// depth shows sky pixels: the images must be those of a renderer that drew the sky from the start.
TEST(RendererSkyTest, SkyLeftOutAfterASkylessFrameComesBackWhenSeen) {
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(0.6f, 0.5f, 0.4f), -1, 0.8f, 0.2f});
  scene.meshes.push_back(MakeBox({3.0f, 0.0f, 1.0f}, {0.5f, 50.0f, 50.0f}, 0));    // a wall filling the view ahead
  scene.meshes.push_back(MakeBox({0.0f, 0.0f, -0.5f}, {20.0f, 20.0f, 0.5f}, 0));  // floor
  Lighting light;
  const Eigen::Isometry3d at_wall = CameraLookingAlongX({0, 0, 1.0});
  Eigen::Isometry3d away = at_wall;  // looking along world -x: floor and sky
  away.linear() << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  auto fresh = [&](const Eigen::Isometry3d& T) {
    auto r = MakeOsmesaRenderer({kWidth, kHeight, 2, 512});
    r->SetScene(scene);
    r->SetLighting(light);
    return r->Render(TestCamera(), T);
  };
  auto sky_pixels = [](const RenderOutput& out) {
    int n = 0;
    for (float z : out.depth_m) n += z == 0.0f ? 1 : 0;
    return n;
  };
  auto r = MakeOsmesaRenderer({kWidth, kHeight, 2, 512});
  r->SetScene(scene);
  r->SetLighting(light);
  const RenderOutput wall = r->Render(TestCamera(), at_wall);
  ASSERT_EQ(sky_pixels(wall), 0);
  const RenderOutput sky = r->Render(TestCamera(), away);  // the sky pass left out, then drawn after the check
  const RenderOutput sky_ref = fresh(away);
  ASSERT_GT(sky_pixels(sky_ref), kWidth * kHeight / 4);
  EXPECT_EQ(sky.depth_m, sky_ref.depth_m);
  EXPECT_EQ(sky.rgb, sky_ref.rgb);
  // The sky is not black where it shows (the colour target is not cleared in perspective frames).
  const std::size_t top_left = 0;
  EXPECT_GT(static_cast<int>(sky.rgb[top_left]) + sky.rgb[top_left + 1] + sky.rgb[top_left + 2], 300);
  // Back at the wall, and colour only (the check needs the depth: the sky is drawn in the frame).
  EXPECT_EQ(r->Render(TestCamera(), at_wall).rgb, wall.rgb);
  EXPECT_EQ(r->Render(TestCamera(), away, {true, false}).rgb, sky_ref.rgb);
}

// RendererParams::flush_triangles hands the draws to the rasteriser in pieces: the same bytes as one piece.
TEST(RendererFlushTest, FlushingInPiecesGivesTheSameImages) {
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(0.6f, 0.5f, 0.4f), -1, 0.3f, 0.5f});
  for (int i = 0; i < 6; ++i) scene.meshes.push_back(MakeBox({4.0f + i, -1.5f + 0.6f * i, 1.0f}, {0.3f, 0.3f, 0.8f}, 0));
  scene.meshes.push_back(MakeBox({0.0f, 0.0f, -0.5f}, {30.0f, 30.0f, 0.5f}, 0));
  Lighting light;
  auto render = [&](int flush_triangles) {
    RendererParams p{kWidth, kHeight, 2, 512};
    p.flush_triangles = flush_triangles;
    auto r = MakeOsmesaRenderer(p);
    r->SetScene(scene);
    r->SetLighting(light);
    return r->Render(TestCamera(), CameraLookingAlongX({0, 0.3, 1.2}));
  };
  const RenderOutput whole = render(0);
  const RenderOutput pieces = render(12);  // a flush after every box
  EXPECT_EQ(whole.rgb, pieces.rgb);
  EXPECT_EQ(whole.depth_m, pieces.depth_m);
}

// RendererParams::split_cell_m draws a large mesh as pieces that the frustum culls one by one. One mesh of 40
// boxes spread over 16 m (with a coarser LOD list beyond 36 m that leaves every other box out) and a floor, under
// two lamps and the sun: from every view, near and far (at 34 m from the mesh all pieces keep the fine list, though
// some are beyond 36 m; at 44 m all take the coarse one), split and unsplit give the same
// depth to the bit and the same colour within 2 grey levels (the lightmap charts are the same, their place in the
// atlas is not, and a piece may be shaded with fewer lamps than the whole mesh: the left-out ones add exactly 0).
TEST(RendererSplitTest, PiecesGiveTheImagesOfTheWholeMesh) {
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(0.6f, 0.6f, 0.6f), -1, 1.0f, 0.0f});
  scene.materials.push_back({Eigen::Vector3f(0.5f, 0.4f, 0.3f), -1, 0.3f, 0.6f});  // glossy: lamp highlights
  scene.meshes.push_back(MakeBox({0.0f, 0.0f, -0.5f}, {12.0f, 12.0f, 0.5f}, 0));
  RenderMesh boxes;
  boxes.material = 1;
  MeshLod coarse{36.0, {}};
  for (int i = 0; i < 40; ++i) {
    const RenderMesh b = MakeBox({-6.0f + 0.4f * i, -2.0f + 0.1f * static_cast<float>(i % 7), 0.3f + 0.02f * i},
                                 {0.15f, 0.2f, 0.3f}, 1);
    const uint32_t base = static_cast<uint32_t>(boxes.positions_world_m.size());
    boxes.positions_world_m.insert(boxes.positions_world_m.end(), b.positions_world_m.begin(), b.positions_world_m.end());
    boxes.normals_world.insert(boxes.normals_world.end(), b.normals_world.begin(), b.normals_world.end());
    boxes.uvs.insert(boxes.uvs.end(), b.uvs.begin(), b.uvs.end());
    for (uint32_t k : b.indices) boxes.indices.push_back(base + k);
    if (i % 2 == 0) {
      for (uint32_t k : b.indices) coarse.indices.push_back(base + k);
    }
  }
  boxes.lods.push_back(coarse);
  scene.meshes.push_back(boxes);
  Lighting l;
  l.sun_direction_world = {-0.3f, 0.2f, -0.9f};
  l.haze_per_m = 0.0f;
  for (const Eigen::Vector3f& p : {Eigen::Vector3f(-3.0f, 0.0f, 2.5f), Eigen::Vector3f(4.0f, -1.0f, 2.5f)}) {
    PointLight lamp;
    lamp.position_world_m = p;
    lamp.color = {0.9f, 0.85f, 0.8f};
    lamp.range_m = 5.0f;
    l.lights.push_back(lamp);
  }
  auto render = [&](double cell_m) {
    RendererParams p{kWidth, kHeight, 2, 1024};
    p.split_cell_m = cell_m;
    p.split_min_triangles = 1;
    auto r = MakeOsmesaRenderer(p);
    r->SetScene(scene);
    r->SetLighting(l);
    std::vector<RenderOutput> out;
    for (const Eigen::Vector3d& eye : {Eigen::Vector3d(-9, -1, 1.2), Eigen::Vector3d(0, -1.5, 1.0), Eigen::Vector3d(-40, -1, 2.0), Eigen::Vector3d(-50, -1, 2.0)}) {
      out.push_back(r->Render(TestCamera(), CameraLookingAlongX(eye)));
    }
    Eigen::Isometry3d side = CameraLookingAlongX({0, -6, 1.5});
    side.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() * side.linear();
    out.push_back(r->Render(TestCamera(), side));
    return out;
  };
  const std::vector<RenderOutput> whole = render(0.0), pieces = render(2.0);
  for (std::size_t v = 0; v < whole.size(); ++v) {
    SCOPED_TRACE("view " + std::to_string(v));
    ASSERT_EQ(whole[v].depth_m.size(), pieces[v].depth_m.size());
    EXPECT_EQ(0, std::memcmp(whole[v].depth_m.data(), pieces[v].depth_m.data(), whole[v].depth_m.size() * sizeof(float)));
    std::size_t drawn = 0;
    for (float z : whole[v].depth_m) drawn += z > 0.0f ? 1 : 0;
    EXPECT_GT(drawn, 200u);  // the view sees the scene
    ASSERT_EQ(whole[v].rgb.size(), pieces[v].rgb.size());
    double sum = 0;
    int worst = 0;
    for (std::size_t i = 0; i < whole[v].rgb.size(); ++i) {
      const int d = std::abs(static_cast<int>(whole[v].rgb[i]) - static_cast<int>(pieces[v].rgb[i]));
      sum += d;
      worst = std::max(worst, d);
    }
    EXPECT_LT(sum / static_cast<double>(whole[v].rgb.size()), 0.05);  // grey levels
    EXPECT_LE(worst, 2);
  }
}

TEST_F(RendererTest, BackFacesAreCulledFrontFacesDrawn) {
  // Camera inside a single-sided box sees nothing (only back faces); outside, it sees the box.
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(0.9f, 0.9f, 0.1f), -1, 1.0f, 0.0f});
  scene.meshes.push_back(MakeBox({0.0f, 0.0f, 1.0f}, {2.0f, 2.0f, 2.0f}, 0));
  renderer_->SetScene(scene);
  const RenderOutput inside = renderer_->Render(TestCamera(), CameraLookingAlongX({0, 0, 1}));
  for (float d : inside.depth_m) ASSERT_EQ(d, 0.0f);
  const RenderOutput outside = renderer_->Render(TestCamera(), CameraLookingAlongX({-10, 0, 1}));
  EXPECT_NEAR(outside.depth_m[(kHeight / 2) * kWidth + kWidth / 2], 8.0, 1e-3);
}

TEST(GlProjectionTest, MatchesPinholeForRandomPoints) {
  CameraModel cam;
  cam.width_px = 640;
  cam.height_px = 480;
  cam.fx_px = 500;
  cam.fy_px = 480;
  cam.cx_px = 310.2;
  cam.cy_px = 245.7;
  const Eigen::Matrix4d P = GlProjectionFromCamera(cam);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d X = Eigen::Vector3d::Random() + Eigen::Vector3d(0, 0, 3);
    const Eigen::Vector4d clip = P * X.homogeneous();
    const double window_x = (clip.x() / clip.w() + 1.0) * 0.5 * cam.width_px;
    const double window_y = (clip.y() / clip.w() + 1.0) * 0.5 * cam.height_px;
    EXPECT_NEAR(window_x - 0.5, cam.fx_px * X.x() / X.z() + cam.cx_px, 1e-9);
    EXPECT_NEAR(window_y - 0.5, cam.fy_px * X.y() / X.z() + cam.cy_px, 1e-9);
  }
}

TEST(RendererValidationTest, RejectsImpossibleCamerasAndBadMeshes) {
  CameraModel cam;
  cam.fx_px = -1;
  EXPECT_THROW(ValidateCamera(cam), std::invalid_argument);
  cam = CameraModel{};
  cam.far_m = cam.near_m;
  EXPECT_THROW(ValidateCamera(cam), std::invalid_argument);
  auto r = MakeOsmesaRenderer({32, 32, 2, 0});
  Scene scene;
  scene.materials.emplace_back();
  RenderMesh mesh;
  mesh.positions_world_m = {Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY()};
  mesh.indices = {0, 1, 3};
  scene.meshes.push_back(mesh);
  EXPECT_THROW(r->SetScene(scene), std::invalid_argument);
}


// Optical frame looking straight down from `position` (image right = world +x, image down = world -y).
Eigen::Isometry3d CameraLookingDown(const Eigen::Vector3d& position) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  T.translation() = position;
  return T;
}

// Mean grey value of a square of pixels around (c, r).
double MeanAround(const RenderOutput& out, int c, int r, int half = 2) {
  double sum = 0;
  int n = 0;
  for (int y = r - half; y <= r + half; ++y) {
    for (int x = c - half; x <= c + half; ++x) {
      const uint8_t* p = &out.rgb[(static_cast<std::size_t>(y) * out.width_px + x) * 3];
      sum += (p[0] + p[1] + p[2]) / 3.0;
      ++n;
    }
  }
  return sum / n;
}

// A grey floor z = 0 seen from 4 m straight above x = 0, in the dark (no sun, no ambient).
class LampTest : public RendererTest {
 protected:
  void SetUp() override {
    Scene scene;
    scene.materials.push_back({Eigen::Vector3f(0.5f, 0.5f, 0.5f), -1, 1.0f, 0.0f});
    scene.meshes.push_back(MakeBox({0.0f, 0.0f, -0.5f}, {20.0f, 20.0f, 0.5f}, 0));
    renderer_->SetScene(scene);
    dark_.shadows = false;
    dark_.haze_per_m = 0.0f;
    dark_.sun_color.setZero();
    dark_.ambient.setZero();
  }
  RenderOutput Shoot(const Lighting& l) {
    renderer_->SetLighting(l);
    return renderer_->Render(TestCamera(), CameraLookingDown({0, 0, 4}));
  }
  Lighting dark_;
};

TEST_F(LampTest, LampLightsTheFloorPerPixelAndFadesWithDistance) {
  EXPECT_LT(MeanAround(Shoot(dark_), 80, 60), 1.0);  // nothing lights the floor
  Lighting l = dark_;
  PointLight lamp;
  lamp.position_world_m = {-1.5f, 0.0f, 1.0f};  // 1 m over the floor, left of the image centre
  lamp.color = {2.0f, 2.0f, 2.0f};
  lamp.spread = 0.0f;
  l.lights.push_back(lamp);
  const RenderOutput out = Shoot(l);
  // The floor under the lamp: irradiance 2 / 1^2 on albedo 0.5 clips to white; pixel of x = -1.5 m at 4 m:
  // u = 80 - 100 * 1.5 / 4.
  const int under = static_cast<int>(std::lround(79.5 - 100.0 * 1.5 / 4.0));
  EXPECT_GT(MeanAround(out, under, 60), 200.0);
  // 2.5 m to the side: distance^2 = 1 + 6.25, cosine 1 / 2.69 -> 0.5 * 2 * 0.37 / 7.25 = 0.051 linear (~58).
  const int side = static_cast<int>(std::lround(79.5 + 100.0 * 1.0 / 4.0));
  const double v_side = MeanAround(out, side, 60);
  EXPECT_GT(v_side, 40.0);
  EXPECT_LT(v_side, 80.0);
  // Confined to a box that does not hold the floor's right half: that half stays dark.
  l.lights[0].bounds_world = Eigen::AlignedBox3f(Eigen::Vector3f(-10, -10, -1), Eigen::Vector3f(-0.5f, 10, 5));
  const RenderOutput boxed = Shoot(l);
  EXPECT_GT(MeanAround(boxed, under, 60), 200.0);
  EXPECT_LT(MeanAround(boxed, side, 60), 1.0);
  // Out of range: nothing.
  l.lights[0].bounds_world.setEmpty();
  l.lights[0].range_m = 2.0f;
  EXPECT_LT(MeanAround(Shoot(l), side, 60), 1.0);
}

TEST_F(LampTest, PanelLobeFavoursItsDirection) {
  Lighting l = dark_;
  PointLight lamp;
  lamp.position_world_m = {0.0f, 0.0f, 1.0f};
  lamp.color = {1.0f, 1.0f, 1.0f};
  lamp.spread = 1.0f;
  lamp.direction_world = {0.0f, 0.0f, -1.0f};
  l.lights.push_back(lamp);
  const double down = MeanAround(Shoot(l), 80, 60);
  l.lights[0].direction_world = {1.0f, 0.0f, 0.0f};  // pointing sideways: the floor below gets nothing
  const double sideways = MeanAround(Shoot(l), 80, 60);
  EXPECT_GT(down, 150.0);
  EXPECT_LT(sideways, 0.2 * down);  // only the lobe's edge reaches the pixels around the centre
}

TEST_F(RendererTest, EmissionFollowsTheLampLevelOrTheSun) {
  Scene scene;
  RenderMaterial lamp_panel{Eigen::Vector3f::Ones(), -1, 1.0f, 0.0f};
  lamp_panel.emissive = {0.5f, 0.5f, 0.5f};
  RenderMaterial daylight = lamp_panel;
  daylight.emissive_daylight = true;
  scene.materials = {lamp_panel, daylight};
  scene.meshes.push_back(MakeBox({-1.0f, 0.0f, -0.5f}, {1.0f, 3.0f, 0.5f}, 0));  // left half: lamp panel
  scene.meshes.push_back(MakeBox({1.0f, 0.0f, -0.5f}, {1.0f, 3.0f, 0.5f}, 1));   // right half: daylight
  renderer_->SetScene(scene);
  Lighting l;
  l.shadows = false;
  l.haze_per_m = 0.0f;
  l.ambient.setZero();
  l.sun_color = {1.0f, 0.0f, 0.0f};           // red daylight
  l.sun_direction_world = {0.0f, 0.0f, 1.0f};  // from below: it lights nothing the camera sees
  l.lamp_emission = 1.0f;
  renderer_->SetLighting(l);
  const RenderOutput on = renderer_->Render(TestCamera(), CameraLookingDown({0, 0, 4}));
  const uint8_t* left = &on.rgb[(60 * kWidth + 40) * 3];
  const uint8_t* right = &on.rgb[(60 * kWidth + 120) * 3];
  EXPECT_NEAR(left[0], std::lround(255 * std::sqrt(0.5)), 2);  // grey glow, display = sqrt(linear)
  EXPECT_NEAR(left[1], left[0], 1);
  EXPECT_GT(right[0], 170);  // the window shows the sun's colour
  EXPECT_LT(right[1], 3);
  l.lamp_emission = 0.0f;  // lights off: the panel goes dark, the window does not
  renderer_->SetLighting(l);
  const RenderOutput off = renderer_->Render(TestCamera(), CameraLookingDown({0, 0, 4}));
  EXPECT_LT(off.rgb[(60 * kWidth + 40) * 3], 3);
  EXPECT_GT(off.rgb[(60 * kWidth + 120) * 3], 170);
}

TEST(RendererShadowTest, MaterialsThatCastNoShadowLetTheSunThrough) {
  auto renderer = MakeOsmesaRenderer({kWidth, kHeight, 2, 1024});
  auto shoot = [&](bool pane_casts_shadow) {
    Scene scene;
    scene.materials.push_back({Eigen::Vector3f(0.5f, 0.5f, 0.5f), -1, 1.0f, 0.0f});
    RenderMaterial pane{Eigen::Vector3f(0.5f, 0.5f, 0.5f), -1, 1.0f, 0.0f};
    pane.casts_shadow = pane_casts_shadow;
    scene.materials.push_back(pane);
    scene.meshes.push_back(MakeBox({0.0f, 0.0f, -0.5f}, {10.0f, 10.0f, 0.5f}, 0));
    scene.meshes.push_back(MakeBox({0.0f, 0.0f, 2.0f}, {1.0f, 1.0f, 0.05f}, 1));  // a slab over the floor
    renderer->SetScene(scene);
    Lighting l;
    l.sun_direction_world = {0.0f, 0.0f, -1.0f};  // straight down: the slab's shadow is right under it
    l.ambient = {0.05f, 0.05f, 0.05f};
    l.haze_per_m = 0.0f;
    renderer->SetLighting(l);
    // From the side, under the slab's height, looking at the floor under it.
    Eigen::Isometry3d T = CameraLookingAlongX({-4, 0, 1});
    T.linear() = T.linear() * Eigen::AngleAxisd(-0.25, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const RenderOutput out = renderer->Render(TestCamera(), T);
    // Floor point (0.3, 0, 0) lies under the slab: find its pixel.
    const Eigen::Vector3d p = T.inverse() * Eigen::Vector3d(0.3, 0, 0);
    const int c = static_cast<int>(std::lround(100.0 * p.x() / p.z() + 79.5));
    const int r = static_cast<int>(std::lround(100.0 * p.y() / p.z() + 59.5));
    return MeanAround(out, c, r, 1);
  };
  const double shaded = shoot(true), lit = shoot(false);
  EXPECT_LT(shaded, 80.0);
  EXPECT_GT(lit, 150.0);
}

// Movable meshes (RenderMesh::node): drawn at their node's pose, moved by SetNodePoses without a new scene; a
// static mesh behind them is seen where they were.
TEST_F(RendererTest, NodeMeshesMoveWithTheirPoses) {
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(0.5f, 0.5f, 0.5f), -1, 0.9f, 0.1f});
  scene.materials.push_back({Eigen::Vector3f(1.0f, 0.0f, 0.0f), -1, 1.0f, 0.0f});
  scene.meshes.push_back(MakeBox({10.5f, 0.0f, 1.0f}, {0.5f, 50.0f, 50.0f}, 0));  // a wall 10 m ahead
  RenderMesh mover = MakeBox({0.0f, 0.0f, 0.0f}, {0.25f, 0.25f, 0.25f}, 1);        // in its node's frame
  mover.node = 0;
  scene.meshes.push_back(mover);
  Eigen::Isometry3d T_world_node = Eigen::Isometry3d::Identity();
  T_world_node.translation() = Eigen::Vector3d(5.0, 0.0, 1.0);  // on the optical axis
  scene.node_poses_world = {T_world_node};
  renderer_->SetScene(scene);
  Lighting light;
  light.shadows = false;
  light.haze_per_m = 0.0f;
  renderer_->SetLighting(light);
  const CameraModel cam = TestCamera();
  const Eigen::Isometry3d T_world_camera = CameraLookingAlongX({0, 0, 1});
  const int centre = 60 * kWidth + 80;
  const RenderOutput before = renderer_->Render(cam, T_world_camera);
  EXPECT_NEAR(before.depth_m[centre], 5.0 - 0.25, 1e-3);
  EXPECT_GT(before.rgb[3 * centre], 60);
  EXPECT_LT(before.rgb[3 * centre + 1], 30);
  // Moved 2 m to the side (world +y: left in the image): the centre shows the wall, the box its new place.
  T_world_node.translation() = Eigen::Vector3d(5.0, 2.0, 1.0);
  renderer_->SetNodePoses({T_world_node});
  const RenderOutput after = renderer_->Render(cam, T_world_camera);
  EXPECT_NEAR(after.depth_m[centre], 10.0, 1e-3);
  const int left = 60 * kWidth + static_cast<int>(std::lround(79.5 - 100.0 * 2.0 / 4.75));
  EXPECT_NEAR(after.depth_m[left], 4.75, 1e-3);
  // Back where it was: the first image again, exactly.
  T_world_node.translation() = Eigen::Vector3d(5.0, 0.0, 1.0);
  renderer_->SetNodePoses({T_world_node});
  EXPECT_EQ(renderer_->Render(cam, T_world_camera).rgb, before.rgb);
  EXPECT_THROW(renderer_->SetNodePoses({}), std::invalid_argument);
}

// A movable mesh under a lamp, with the lamp light baked (the default): it is drawn where SetNodePoses puts it,
// lamp-lit per pixel (a baked copy would stay at its first pose), and it is brighter near the lamp.
TEST_F(RendererTest, MovableMeshUnderABakedLampFollowsItsPose) {
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(0.5f, 0.5f, 0.5f), -1, 0.9f, 0.1f});
  scene.materials.push_back({Eigen::Vector3f(0.8f, 0.8f, 0.8f), -1, 1.0f, 0.0f});
  scene.meshes.push_back(MakeBox({10.5f, 0.0f, 1.0f}, {0.5f, 50.0f, 50.0f}, 0));  // a wall 10 m ahead
  RenderMesh mover = MakeBox({0.0f, 0.0f, 0.0f}, {0.25f, 0.25f, 0.25f}, 1);
  mover.node = 0;
  scene.meshes.push_back(mover);
  Eigen::Isometry3d T_world_node = Eigen::Isometry3d::Identity();
  T_world_node.translation() = Eigen::Vector3d(5.0, 0.0, 1.0);
  scene.node_poses_world = {T_world_node};
  renderer_->SetScene(scene);
  Lighting light;
  light.shadows = false;
  light.haze_per_m = 0.0f;
  light.ambient = Eigen::Vector3f(0.05f, 0.05f, 0.05f);
  light.sun_direction_world = {0.0f, 0.0f, 1.0f};  // from below: the sun lights nothing the camera sees
  PointLight lamp;
  lamp.position_world_m = {4.0f, 0.0f, 1.0f};  // 0.75 m in front of the box's near face
  lamp.direction_world = {1.0f, 0.0f, 0.0f};   // towards the box
  lamp.range_m = 3.0f;
  light.lights.push_back(lamp);
  renderer_->SetLighting(light);
  const CameraModel cam = TestCamera();
  const Eigen::Isometry3d T_world_camera = CameraLookingAlongX({0, 0, 1});
  const int centre = 60 * kWidth + 80;
  const RenderOutput near_lamp = renderer_->Render(cam, T_world_camera);
  EXPECT_NEAR(near_lamp.depth_m[centre], 4.75, 1e-3);
  T_world_node.translation() = Eigen::Vector3d(7.0, 0.0, 1.0);  // 2.75 m from the lamp: dimmer
  renderer_->SetNodePoses({T_world_node});
  const RenderOutput far_from_lamp = renderer_->Render(cam, T_world_camera);
  EXPECT_NEAR(far_from_lamp.depth_m[centre], 6.75, 1e-3);
  EXPECT_GT(static_cast<int>(near_lamp.rgb[3 * centre]), static_cast<int>(far_from_lamp.rgb[3 * centre]) + 10);
}

// A box room (floor, a block, a smooth tilted strip) under two boxed lamps and the sun: with the lamps' diffuse
// light baked into the lightmap, the colour matches per-pixel lamp shading within the lightmap's interpolation,
// and the depth is the same to the bit.
TEST(RendererLightmapTest, BakedLampLightMatchesPerPixelShadingAndKeepsDepth) {
  RendererParams per_pixel_params{kWidth, kHeight, 2, 1024};
  per_pixel_params.bake_lamp_light = false;
  RendererParams baked_params{kWidth, kHeight, 2, 1024};
  baked_params.bake_sun_light = false;  // the lamps alone (RendererSunBakeTest below: the sun too)
  auto baked = MakeOsmesaRenderer(baked_params);
  auto per_pixel = MakeOsmesaRenderer(per_pixel_params);
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(0.6f, 0.6f, 0.6f), -1, 1.0f, 0.0f});  // matte
  scene.materials.push_back({Eigen::Vector3f(0.5f, 0.4f, 0.3f), -1, 0.8f, 0.2f});  // rough: no lamp highlight
  scene.meshes.push_back(MakeBox({0.0f, 0.0f, -0.5f}, {6.0f, 6.0f, 0.5f}, 0));
  scene.meshes.push_back(MakeBox({2.0f, 0.5f, 0.4f}, {0.4f, 0.6f, 0.4f}, 1));
  RenderMesh strip;  // smooth normals: one chart per triangle
  strip.material = 0;
  for (int i = 0; i <= 8; ++i) {
    const float a = -0.8f + 0.2f * static_cast<float>(i);
    for (float y : {-1.5f, -0.5f}) {
      strip.positions_world_m.emplace_back(3.0f + 0.5f * std::sin(a), y, 0.6f + 0.5f * std::cos(a));
      strip.normals_world.emplace_back(std::sin(a), 0.0f, std::cos(a));
      strip.uvs.emplace_back(0.0f, 0.0f);
    }
    if (i > 0) {
      const uint32_t b = static_cast<uint32_t>(2 * i);
      for (uint32_t k : {b - 2, b, b + 1, b - 2, b + 1, b - 1}) strip.indices.push_back(k);
    }
  }
  scene.meshes.push_back(strip);
  Lighting l;
  l.sun_direction_world = {-0.3f, 0.2f, -0.9f};
  l.ambient = {0.1f, 0.1f, 0.1f};
  l.haze_per_m = 0.0f;
  for (const Eigen::Vector3f& p : {Eigen::Vector3f(1.5f, 0.0f, 2.5f), Eigen::Vector3f(3.5f, -1.0f, 2.5f)}) {
    PointLight lamp;
    lamp.position_world_m = p;
    lamp.color = {0.9f, 0.85f, 0.8f};
    lamp.range_m = 6.0f;
    lamp.bounds_world = Eigen::AlignedBox3f(Eigen::Vector3f(-5, -5, -1), Eigen::Vector3f(5, 5, 3));
    l.lights.push_back(lamp);
  }
  Eigen::Isometry3d T = CameraLookingAlongX({-1.0, 0.0, 1.5});
  T.linear() = T.linear() * Eigen::AngleAxisd(-0.35, Eigen::Vector3d::UnitX()).toRotationMatrix();
  RenderOutput a, b;
  for (Renderer* r : {baked.get(), per_pixel.get()}) {
    r->SetScene(scene);
    r->SetLighting(l);
    (r == baked.get() ? a : b) = r->Render(TestCamera(), T);
  }
  ASSERT_EQ(a.depth_m.size(), b.depth_m.size());
  EXPECT_EQ(0, std::memcmp(a.depth_m.data(), b.depth_m.data(), a.depth_m.size() * sizeof(float)));
  ASSERT_EQ(a.rgb.size(), b.rgb.size());
  double sum = 0;
  int worst = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    const int d = std::abs(static_cast<int>(a.rgb[i]) - static_cast<int>(b.rgb[i]));
    sum += d;
    worst = std::max(worst, d);
  }
  EXPECT_LT(sum / static_cast<double>(a.rgb.size()), 0.5);  // grey levels
  EXPECT_LE(worst, 6);
  // The lamps do light the scene: without them it is darker.
  l.lights.clear();
  baked->SetLighting(l);
  const RenderOutput dark = baked->Render(TestCamera(), T);
  double lit_minus_dark = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) lit_minus_dark += a.rgb[i] - dark.rgb[i];
  EXPECT_GT(lit_minus_dark / static_cast<double>(a.rgb.size()), 3.0);
}

// The lamp room of RendererLightmapTest with a tall block that throws a sun shadow across the floor: with the
// sun's visibility baked into the lightmap (the default) the image matches the per-pixel shadow-map lookup
// (bake_sun_light = false) but for the shadow edges, filtered over the 1/16 m texels, the depth is the same to
// the bit, and moving the sun re-bakes (the shadow moves with it).
TEST(RendererSunBakeTest, BakedSunShadowMatchesThePerPixelLookupAndFollowsTheSun) {
  RendererParams per_pixel_params{kWidth, kHeight, 2, 2048};
  per_pixel_params.bake_sun_light = false;
  auto baked = MakeOsmesaRenderer({kWidth, kHeight, 2, 2048});
  auto per_pixel = MakeOsmesaRenderer(per_pixel_params);
  Scene scene;
  scene.materials.push_back({Eigen::Vector3f(0.6f, 0.6f, 0.6f), -1, 1.0f, 0.0f});  // matte
  scene.materials.push_back({Eigen::Vector3f(0.5f, 0.4f, 0.3f), -1, 0.3f, 0.5f});  // glossy: sun highlight
  scene.meshes.push_back(MakeBox({0.0f, 0.0f, -0.5f}, {6.0f, 6.0f, 0.5f}, 0));
  scene.meshes.push_back(MakeBox({2.0f, 0.8f, 0.6f}, {0.3f, 0.3f, 0.6f}, 1));
  Lighting l;
  l.sun_direction_world = Eigen::Vector3f(-0.2f, -0.5f, -0.8f).normalized();
  l.ambient = {0.1f, 0.1f, 0.1f};
  l.haze_per_m = 0.0f;
  PointLight lamp;
  lamp.position_world_m = {1.5f, 0.0f, 2.5f};
  lamp.color = {0.5f, 0.5f, 0.5f};
  lamp.range_m = 6.0f;
  lamp.bounds_world = Eigen::AlignedBox3f(Eigen::Vector3f(-5, -5, -1), Eigen::Vector3f(5, 5, 3));
  l.lights.push_back(lamp);
  Eigen::Isometry3d T = CameraLookingAlongX({-1.0, 0.0, 1.8});
  T.linear() = T.linear() * Eigen::AngleAxisd(-0.45, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (Renderer* r : {baked.get(), per_pixel.get()}) {
    r->SetScene(scene);
    r->SetLighting(l);
  }
  // Mean absolute difference (grey levels), share of values off by more than 8, and how much of the floor
  // changed between two suns (the shadow moved).
  struct Diff {
    double mean = 0, share_over_8 = 0;
  };
  auto diff = [](const RenderOutput& a, const RenderOutput& b) {
    Diff d;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) {
      const int e = std::abs(static_cast<int>(a.rgb[i]) - static_cast<int>(b.rgb[i]));
      d.mean += e;
      d.share_over_8 += e > 8;
    }
    d.mean /= static_cast<double>(a.rgb.size());
    d.share_over_8 /= static_cast<double>(a.rgb.size());
    return d;
  };
  RenderOutput first_sun;
  for (int sun = 0; sun < 2; ++sun) {
    if (sun == 1) {
      l.sun_direction_world = Eigen::Vector3f(0.5f, -0.3f, -0.8f).normalized();
      baked->SetLighting(l);
      per_pixel->SetLighting(l);
    }
    const RenderOutput a = baked->Render(TestCamera(), T);
    const RenderOutput b = per_pixel->Render(TestCamera(), T);
    ASSERT_EQ(a.depth_m.size(), b.depth_m.size());
    EXPECT_EQ(0, std::memcmp(a.depth_m.data(), b.depth_m.data(), a.depth_m.size() * sizeof(float)));
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    const Diff d = diff(a, b);
    EXPECT_LT(d.mean, 0.5) << "sun " << sun;
    EXPECT_LT(d.share_over_8, 0.01) << "sun " << sun;
    // There is a shadow: the per-pixel image has dark floor pixels (the sun is most of the floor's light),
    // and the baked image has them too.
    auto dark = [](const RenderOutput& o) {
      int n = 0;
      for (std::size_t i = 0; i < o.rgb.size(); i += 3) n += o.rgb[i] < 110 && o.depth_m[i / 3] > 0.0f;
      return n;
    };
    EXPECT_GT(dark(b), 200) << "sun " << sun;
    EXPECT_NEAR(dark(a), dark(b), 0.1 * dark(b)) << "sun " << sun;
    if (sun == 0) {
      first_sun = a;
    } else {
      EXPECT_GT(diff(a, first_sun).share_over_8, 0.02);  // re-baked for the new sun
    }
  }
}

}  // namespace
}  // namespace simloc::render
