// Render scene: the rendered world agrees with the exact ray caster, paths drape over the terrain, posters
// carry features, and the PLY export holds the same triangles.
#include "sim/scene/render_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <iostream>
#include <string>
#include <cstdio>
#include <array>

#include <sys/wait.h>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/sensors/camera_sensor.h"
#include "sim/world/walking_people.h"
#include "sim/world/world_raycaster.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

// Rolling terrain 40 x 30 m at 0.5 m with a box, a rotated box, a cylinder, a sphere and a capsule.
WorldDescription TestWorld() {
  WorldDescription w;
  w.name = "render_scene_test";
  Material ground;
  ground.name = "grass";
  ground.texture = TextureKind::kGrass;
  ground.color_rgb = {0.2, 0.35, 0.1};
  Material stone;
  stone.name = "brick";
  stone.texture = TextureKind::kBrick;
  stone.texture_scale_m = 2.0;
  Material poster;
  poster.name = "poster";
  poster.texture = TextureKind::kPoster;
  poster.texture_seed = 5;
  Material path;
  path.name = "asphalt";
  path.texture = TextureKind::kAsphalt;
  w.materials = {ground, stone, poster, path};
  Heightfield& t = w.terrain;
  t.cols = 81;
  t.rows = 61;
  t.cell_m = 0.5;
  t.origin_x_m = -10;
  t.origin_y_m = -15;
  t.material = 0;
  for (int j = 0; j < t.rows; ++j) {
    for (int i = 0; i < t.cols; ++i) {
      const double x = t.origin_x_m + i * t.cell_m, y = t.origin_y_m + j * t.cell_m;
      t.heights_m.push_back(static_cast<float>(0.4 * std::sin(0.3 * x) * std::cos(0.25 * y) + 0.02 * x));
    }
  }
  auto add = [&](ShapeKind kind, const Isometry3& T, int material) -> Shape& {
    Shape s;
    s.kind = kind;
    s.T_world_shape = T;
    s.material = material;
    w.shapes.push_back(s);
    return w.shapes.back();
  };
  add(ShapeKind::kBox, MakePose(8, 2, 1, 0, 0, 0.3), 1).half_extents_m = {0.5, 1.5, 1.0};
  add(ShapeKind::kBox, MakePose(10, -3, 1.5, 0.2, 0.1, -0.5), 2).half_extents_m = {0.05, 1.0, 0.7};
  Shape& cyl = add(ShapeKind::kCylinder, MakePose(6, -1, 1.0, 0, 0, 0), 1);
  cyl.radius_m = 0.3;
  cyl.half_height_m = 1.0;
  add(ShapeKind::kSphere, MakePose(9, 0.5, 2.5, 0, 0, 0), 1).radius_m = 0.5;
  Shape& cap = add(ShapeKind::kCapsule, MakePose(7, 3.5, 1.2, 0.4, 0.0, 0.0), 1);
  cap.radius_m = 0.25;
  cap.half_height_m = 0.5;
  WorldPath p;
  p.name = "loop";
  p.points_m = {{-5, -5}, {15, -5}, {15, 8}, {-5, 8}};
  p.closed = true;
  p.width_m = 2.0;
  p.material = 3;
  w.paths.push_back(p);
  return w;
}

constexpr int kWidth = 160;
constexpr int kHeight = 120;

TEST(RenderSceneTest, RenderedDepthAgreesWithRayCasterPerPixel) {
  WorldDescription world = TestWorld();
  world.paths.clear();  // the ray caster does not know paths (they float 2 cm over the terrain)
  const render::Scene scene = BuildRenderScene(world);
  auto renderer = render::MakeOsmesaRenderer({kWidth, kHeight, 2, 1024});
  renderer->SetScene(scene);
  renderer->SetLighting(RenderLightingFromWorld(world.lighting));
  const WorldRaycaster caster(world);
  CameraParams cp;
  cp.width_px = kWidth;
  cp.height_px = kHeight;
  cp.hfov_rad = 70.0 * std::numbers::pi / 180.0;
  const CameraIntrinsics k = CameraIntrinsicsFromParams(cp);
  const render::CameraModel cam = CameraModelFromIntrinsics(k);

  std::vector<double> errors;
  int hits_render_only = 0, hits_caster_only = 0;
  for (const Isometry3& T_world_body : {MakePose(0, 0, 1.2, 0, 0.08, 0.0), MakePose(1, -4, 1.0, 0.05, 0.02, 0.5),
                                        MakePose(2, 4, 2.0, 0, 0.2, -0.4)}) {
    const Eigen::Isometry3d T_world_camera = T_world_body * T_body_optical();
    const render::RenderOutput out = renderer->Render(cam, T_world_camera);
    for (int r = 1; r + 1 < kHeight; ++r) {
      for (int c = 1; c + 1 < kWidth; ++c) {
        const float d = out.depth_m[r * kWidth + c];
        // Edges excluded: pixels whose 3x3 neighbourhood spans a depth step (or the sky) are ambiguous by
        // up to a pixel in both methods.
        float lo = d, hi = d;
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const float n = out.depth_m[(r + dr) * kWidth + c + dc];
            lo = std::min(lo, n);
            hi = std::max(hi, n);
          }
        }
        const Eigen::Vector3d ray_cam((c - k.cx_px) / k.fx_px, (r - k.cy_px) / k.fy_px, 1.0);
        const Eigen::Vector3d dir = (T_world_camera.linear() * ray_cam).normalized();
        const auto hit = caster.CastFirst(T_world_camera.translation(), dir, 10.0 * ray_cam.norm());
        if (lo <= 0.0f || hi - lo > 0.05f * hi) continue;
        if (d > 10.0f) continue;  // the requirement is stated at <= 10 m
        if (!hit) {
          ++hits_render_only;
          continue;
        }
        errors.push_back(std::abs(d - hit->range_m / ray_cam.norm()));
      }
    }
    // Rays the caster hits but the render shows as sky, away from edges.
    for (int r = 1; r + 1 < kHeight; r += 3) {
      for (int c = 1; c + 1 < kWidth; c += 3) {
        bool all_sky = true;
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) all_sky = all_sky && out.depth_m[(r + dr) * kWidth + c + dc] == 0.0f;
        }
        if (!all_sky) continue;
        const Eigen::Vector3d ray_cam((c - k.cx_px) / k.fx_px, (r - k.cy_px) / k.fy_px, 1.0);
        const Eigen::Vector3d dir = (T_world_camera.linear() * ray_cam).normalized();
        if (caster.CastFirst(T_world_camera.translation(), dir, 400.0)) ++hits_caster_only;
      }
    }
  }
  ASSERT_GT(errors.size(), 20000u);
  std::sort(errors.begin(), errors.end());
  const double p99 = errors[errors.size() * 99 / 100];
  const double p50 = errors[errors.size() / 2];
  std::cout << "depth vs ray caster over " << errors.size() << " pixels within 10 m: median " << p50 * 1000
            << " mm, 99th percentile " << p99 * 1000 << " mm, max " << errors.back() * 1000 << " mm\n";
  EXPECT_LT(p99, 0.01);   // 99 % of non-edge pixels within 1 cm at <= 10 m
  EXPECT_LT(p50, 0.001);  // typical pixels agree to a millimetre (tessellation only affects round shapes)
  EXPECT_LT(hits_render_only, static_cast<int>(errors.size() / 1000));
  EXPECT_EQ(hits_caster_only, 0);
}

// Walking people: the camera sees a person where the laser does at that time. A person crosses the view from
// left to right; at t = 2 s it stands on the optical axis (rendered depth = the caster's range to its torso), at
// t = 6 s it has walked on and the same pixel shows what is behind it. The static PLY export leaves people out.
TEST(RenderSceneTest, WalkingPersonIsSeenWhereTheCasterSeesItAndMovesOn) {
  WorldDescription world = TestWorld();
  world.paths.clear();
  WalkingPerson person;
  person.name = "walker";
  person.route_m = {{6.0, 2.0}, {6.0, -6.0}};  // walks south (camera's left to right) across the axis y = 0
  person.speed_mps = 1.0;
  person.body = PersonBody(1.75, 1, 1, 1);
  world.people.push_back(person);
  const render::Scene scene = BuildRenderScene(world);
  ASSERT_EQ(scene.node_poses_world.size(), static_cast<std::size_t>(kPersonNodes));
  auto renderer = render::MakeOsmesaRenderer({kWidth, kHeight, 2, 1024});
  renderer->SetScene(scene);
  renderer->SetLighting(RenderLightingFromWorld(world.lighting));
  const WorldRaycaster caster(world);
  CameraParams cp;
  cp.width_px = kWidth;
  cp.height_px = kHeight;
  cp.hfov_rad = 70.0 * std::numbers::pi / 180.0;
  const CameraIntrinsics k = CameraIntrinsicsFromParams(cp);
  const render::CameraModel cam = CameraModelFromIntrinsics(k);
  // Level camera at the torso's height over the terrain at the person's feet, looking along +x.
  const double ground = world.terrain.HeightAt(6.0, 0.0);
  const Eigen::Isometry3d T_world_camera = MakePose(0, 0, ground + 1.2, 0, 0, 0) * T_body_optical();
  const int c = static_cast<int>(std::lround(k.cx_px)), r = static_cast<int>(std::lround(k.cy_px));
  const Eigen::Vector3d ray_cam((c - k.cx_px) / k.fx_px, (r - k.cy_px) / k.fy_px, 1.0);
  const Eigen::Vector3d dir = (T_world_camera.linear() * ray_cam).normalized();
  auto laser = [&](double t_s) {
    std::vector<int> owner;
    const DynamicShapes people(PeopleShapesAt(world, t_s, &owner), owner);
    return caster.CastFirst(T_world_camera.translation(), dir, 100.0, &people);
  };
  renderer->SetNodePoses(PeopleNodePoses(world, 2.0));
  const render::RenderOutput at2 = renderer->Render(cam, T_world_camera);
  const auto hit2 = laser(2.0);
  ASSERT_TRUE(hit2);
  EXPECT_EQ(hit2->dynamic_group, 0);
  EXPECT_NEAR(hit2->range_m, 5.8, 0.15);  // the arm or torso nearest the camera
  EXPECT_NEAR(at2.depth_m[r * kWidth + c], hit2->range_m / ray_cam.norm(), 0.01);
  renderer->SetNodePoses(PeopleNodePoses(world, 6.0));
  const render::RenderOutput at6 = renderer->Render(cam, T_world_camera);
  const auto hit6 = laser(6.0);
  EXPECT_TRUE(!hit6 || hit6->dynamic_group < 0);
  EXPECT_GT(at6.depth_m[r * kWidth + c] == 0.0f ? 1e9 : at6.depth_m[r * kWidth + c], 6.5);  // behind it, or sky
  if (hit6) {
    EXPECT_NEAR(at6.depth_m[r * kWidth + c], hit6->range_m / ray_cam.norm(), 0.01);
  }
  // The world mesh export is static: the same with and without the person.
  const test_support::ScopedTempDir tmp;
  WorldDescription without = world;
  without.people.clear();
  ExportScenePly(scene, tmp.path() / "with.ply");
  ExportScenePly(BuildRenderScene(without), tmp.path() / "without.ply");
  EXPECT_EQ(std::filesystem::file_size(tmp.path() / "with.ply"), std::filesystem::file_size(tmp.path() / "without.ply"));
}

TEST(RenderSceneTest, TerrainMeshIsTheHeightfieldAndPathsDrapeOverIt) {
  const WorldDescription world = TestWorld();
  RenderSceneParams params;
  const render::Scene scene = BuildRenderScene(world, params);
  std::size_t terrain_vertices = 0;
  int path_meshes = 0;
  for (const render::RenderMesh& m : scene.meshes) {
    if (m.decal) {
      ++path_meshes;
      for (const Eigen::Vector3f& p : m.positions_world_m) {
        ASSERT_NEAR(p.z() - world.terrain.HeightAt(p.x(), p.y()), params.path_lift_m, 1e-4);
      }
    } else if (m.material == 0) {
      terrain_vertices += m.positions_world_m.size();
      // Full-resolution triangles use only heightfield samples; the extra vertices are the LOD skirts.
      for (uint32_t idx : m.indices) {
        const Eigen::Vector3f& p = m.positions_world_m[idx];
        ASSERT_NEAR(p.z(), world.terrain.HeightAt(p.x(), p.y()), 1e-5);
      }
      for (const Eigen::Vector3f& p : m.positions_world_m) {
        const double dz = world.terrain.HeightAt(p.x(), p.y()) - p.z();
        ASSERT_TRUE(std::abs(dz) < 1e-5 || std::abs(dz - params.terrain_skirt_m) < 1e-5) << dz;
      }
      ASSERT_EQ(m.lods.size(), 2u);
      EXPECT_LT(m.lods[1].indices.size(), m.lods[0].indices.size());
      EXPECT_LT(m.lods[0].indices.size(), m.indices.size());
    }
  }
  EXPECT_EQ(path_meshes, 1);
  EXPECT_GE(terrain_vertices, static_cast<std::size_t>(world.terrain.cols * world.terrain.rows));
  // Textures: grass, brick, poster, asphalt.
  EXPECT_EQ(scene.textures.size(), 4u);
}

TEST(RenderSceneTest, TexturedMaterialsKeepTheirMeanTint) {
  const WorldDescription world = TestWorld();
  const render::Scene scene = BuildRenderScene(world);
  const render::RenderMaterial& grass = scene.materials[0];
  const Eigen::Vector3f mean = grass.base_color.cwiseProduct(render::MeanLinearColor(scene.textures[grass.texture]));
  EXPECT_TRUE(mean.isApprox(world.materials[0].color_rgb.cast<float>(), 1e-3f));
}

TEST(RenderSceneTest, PosterViewHasManyOrbFeatures) {
  WorldDescription world = TestWorld();
  const render::Scene scene = BuildRenderScene(world);
  auto renderer = render::MakeOsmesaRenderer({320, 240, 2, 0});
  renderer->SetScene(scene);
  render::Lighting light = RenderLightingFromWorld(world.lighting);
  renderer->SetLighting(light);
  // Look at the poster box (10, -3, 1.5) from 2.5 m in front of its face.
  const Isometry3& T_poster = world.shapes[1].T_world_shape;
  const Eigen::Vector3d normal = T_poster.linear().col(0);
  const Eigen::Vector3d eye = T_poster.translation() - 2.2 * normal;
  const double yaw = std::atan2(normal.y(), normal.x());
  const Isometry3 T_world_body = MakePose(eye, Rpy{0, 0, yaw});
  CameraParams cp;
  cp.width_px = 320;
  cp.height_px = 240;
  const render::RenderOutput out =
      renderer->Render(CameraModelFromIntrinsics(CameraIntrinsicsFromParams(cp)), T_world_body * T_body_optical());
  const cv::Mat rgb(240, 320, CV_8UC3, const_cast<uint8_t*>(out.rgb.data()));
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  std::vector<cv::KeyPoint> keypoints;
  cv::ORB::create(1000)->detect(gray, keypoints);
  std::cout << "ORB keypoints on a 320x240 poster view: " << keypoints.size() << "\n";
  EXPECT_GT(keypoints.size(), 200u);
}

TEST(RenderSceneTest, PlyExportHoldsEveryTriangle) {
  const render::Scene scene = BuildRenderScene(TestWorld());
  std::size_t vertices = 0, faces = 0;
  for (const render::RenderMesh& m : scene.meshes) {
    vertices += m.positions_world_m.size();
    faces += m.indices.size() / 3;
  }
  const test_support::ScopedTempDir tmp;
  const std::filesystem::path file = tmp / "scene.ply";
  ExportScenePly(scene, file);
  std::ifstream in(file, std::ios::binary);
  std::string line, header;
  while (std::getline(in, line) && line != "end_header") header += line + "\n";
  EXPECT_NE(header.find("element vertex " + std::to_string(vertices) + "\n"), std::string::npos);
  EXPECT_NE(header.find("element face " + std::to_string(faces) + "\n"), std::string::npos);
  const std::size_t body_start = static_cast<std::size_t>(in.tellg());
  EXPECT_EQ(std::filesystem::file_size(file), body_start + vertices * 15 + faces * 13);
  EXPECT_THROW(ExportScenePly(scene, "/nonexistent_dir/x.ply"), simloc::InputError);
}

// Runs the real binary; returns the exit code and stderr.
std::pair<int, std::string> RunSimloc(const std::string& args) {
  const std::string cmd = std::string(SIMLOC_BINARY) + " " + args + " 2>&1 >/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string err;
  std::array<char, 512> buf;
  while (pipe && fgets(buf.data(), buf.size(), pipe)) err += buf.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WEXITSTATUS(status), err};
}

TEST(RenderCliTest, BadInputExitsTwoNamingFileAndKey) {
  // tests/CMakeLists.txt builds the binary before this test: missing means broken, not skipped.
  ASSERT_TRUE(std::filesystem::exists(SIMLOC_BINARY)) << SIMLOC_BINARY;
  const std::string world = std::string(SIMLOC_DATA_DIR) + "/worlds/flat_box.yaml";
  const test_support::ScopedTempDir tmp;
  const std::string out = (tmp / "render.png").string();
  struct Case {
    std::string args, must_contain;
  } cases[] = {
      {"render " + world + " --pose 1e6,0,1,0,0,0 --out " + out, "'--pose'"},       // outside the world
      {"render " + world + " --pose 0,0,-50,0,0,0 --out " + out, "below the terrain"},
      {"render " + world + " --pose 0,0,1,0,0 --out " + out, "'--pose'"},           // five numbers
      {"render " + world + " --pose 0,0,1,0,0,0 --hfov 0 --out " + out, "'--hfov'"},  // impossible intrinsics
      {"render " + world + " --pose 0,0,1,0,0,0 --out /nonexistent_dir/x.png", "'--out'"},
      {"render no_such_world --pose 0,0,1,0,0,0 --out " + out, "no_such_world.yaml"},
  };
  for (const Case& c : cases) {
    const auto [code, err] = RunSimloc(c.args);
    EXPECT_EQ(code, 2) << c.args << "\n" << err;
    EXPECT_NE(err.find(c.must_contain), std::string::npos) << c.args << "\n" << err;
  }
  EXPECT_NE(RunSimloc("render " + world + " --pose 1e6,0,1,0,0,0 --out " + out).second.find(world),
            std::string::npos);  // the world file is named
  const auto [ok_code, ok_err] = RunSimloc("render " + world + " --pose 0,0,1,0,0,0 --width 64 --height 48 --out " + out);
  EXPECT_EQ(ok_code, 0) << ok_err;
  EXPECT_TRUE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace simloc::sim
