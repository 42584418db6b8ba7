// Camera sensor: intrinsics and their validation, the lens model against OpenCV's projection, seeded noise and
// the pan/tilt mount (the capture schedule is the runner's: tests/sim/scenario/tick_schedule_test.cc).
#include "sim/sensors/camera_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "sim/scene/render_scene.h"

namespace simloc::sim {
namespace {

constexpr double kPi = std::numbers::pi;

CameraParams SmallCamera() {
  CameraParams p;
  p.width_px = 160;
  p.height_px = 120;
  p.hfov_rad = 60.0 * kPi / 180.0;
  p.pixel_noise = 0.0;
  return p;
}

// Flat ground, plus one small red box straight ahead and off-centre.
WorldDescription BoxWorld(const Eigen::Vector3d& box_center) {
  WorldDescription w;
  Material ground;
  ground.color_rgb = {0.3, 0.3, 0.3};
  Material red;
  red.color_rgb = {1.0, 0.0, 0.0};
  red.roughness = 1.0;
  w.materials = {ground, red};
  w.terrain.cols = w.terrain.rows = 3;
  w.terrain.cell_m = 40;
  w.terrain.origin_x_m = w.terrain.origin_y_m = -40;
  w.terrain.heights_m.assign(9, 0.0f);
  Shape s;
  s.T_world_shape = MakePose(box_center, Rpy{});
  s.half_extents_m = Eigen::Vector3d::Constant(0.06);
  s.material = 1;
  w.shapes.push_back(s);
  return w;
}

std::unique_ptr<render::Renderer> RendererFor(const WorldDescription& w) {
  auto r = render::MakeOsmesaRenderer({160, 120, 2, 0});
  r->SetScene(BuildRenderScene(w));
  render::Lighting l = RenderLightingFromWorld(w.lighting);
  l.shadows = false;
  l.haze_per_m = 0;
  r->SetLighting(l);
  return r;
}

Eigen::Vector2d RedCentroid(const Image& img) {
  double su = 0, sv = 0;
  int n = 0;
  const int w = img.intrinsics.width_px;
  for (int r = 0; r < img.intrinsics.height_px; ++r) {
    for (int c = 0; c < w; ++c) {
      const uint8_t* p = &img.rgb[(r * w + c) * 3];
      if (p[0] > 80 && p[1] < 40 && p[2] < 40) {
        su += c;
        sv += r;
        ++n;
      }
    }
  }
  EXPECT_GT(n, 0);
  return {su / n, sv / n};
}

TEST(CameraSensorTest, IntrinsicsFromFieldOfView) {
  const CameraIntrinsics k = CameraIntrinsicsFromParams(SmallCamera());
  EXPECT_NEAR(k.fx_px, 80.0 / std::tan(30.0 * kPi / 180.0), 1e-9);
  EXPECT_EQ(k.fx_px, k.fy_px);
  EXPECT_EQ(k.cx_px, 79.5);
  EXPECT_EQ(k.cy_px, 59.5);
}

TEST(CameraSensorTest, ImpossibleIntrinsicsAreInputErrorsNamingTheKey) {
  auto expect_key = [](CameraParams p, const std::string& key) {
    try {
      CameraIntrinsicsFromParams(p, "robots/test.yaml");
      ADD_FAILURE() << "no error for " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_EQ(e.file(), "robots/test.yaml");
    }
  };
  CameraParams p = SmallCamera();
  p.hfov_rad = 0;
  expect_key(p, "camera.hfov_deg");
  p.hfov_rad = kPi;
  expect_key(p, "camera.hfov_deg");
  p = SmallCamera();
  p.width_px = 0;
  expect_key(p, "camera.width");
  p = SmallCamera();
  p.fx_px = -100;
  p.fy_px = 100;
  expect_key(p, "camera.fx");
  p = SmallCamera();
  p.cx_px = 500;
  p.cy_px = 60;
  expect_key(p, "camera.cx");
  p = SmallCamera();
  p.pixel_noise = -1;
  expect_key(p, "camera.pixel_noise");
}

TEST(CameraSensorTest, PinholeAndDistortedProjectionMatchOpenCv) {
  const Eigen::Vector3d box(6.0, 1.6, 1.9);
  const WorldDescription world = BoxWorld(box);
  auto renderer = RendererFor(world);
  const Isometry3 T_world_base = MakePose(0, 0, 0, 0, 0, 0);
  Isometry3 T_base_camera = MakePose(0, 0, 1.0, 0, 0, 0) * T_body_optical();
  for (double k1 : {0.0, -0.25, 0.15}) {
    CameraParams p = SmallCamera();
    p.k1 = k1;
    p.k2 = k1 * 0.2;
    p.p1 = 0.002;
    p.p2 = -0.001;
    CameraSensor camera(p, *renderer, 1);
    const Image img = camera.Capture(0.0, T_world_base, T_base_camera);
    ASSERT_EQ(img.rgb.size(), 160u * 120u * 3u);
    ASSERT_EQ(img.depth_m.size(), 160u * 120u);
    const CameraIntrinsics& k = img.intrinsics;
    const Eigen::Vector3d X = (T_world_base * T_base_camera).inverse() * box;
    std::vector<cv::Point3d> object = {{X.x(), X.y(), X.z()}};
    std::vector<cv::Point2d> image;
    cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                      cv::Matx33d(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1),
                      cv::Vec<double, 5>(k.k1, k.k2, k.p1, k.p2, k.k3), image);
    const Eigen::Vector2d c = RedCentroid(img);
    EXPECT_NEAR(c.x(), image[0].x, 0.7) << "k1 " << k1;
    EXPECT_NEAR(c.y(), image[0].y, 0.7) << "k1 " << k1;
    // Barrel/pincushion remapping must not leave black borders: corners see the ground or the sky.
    for (std::size_t i : {std::size_t{0}, img.rgb.size() - 3}) {
      EXPECT_GT(img.rgb[i] + img.rgb[i + 1] + img.rgb[i + 2], 30) << "k1 " << k1;
    }
  }
}

TEST(CameraSensorTest, PixelNoiseIsSeededWithTheConfiguredSigma) {
  const WorldDescription world = BoxWorld({6, 0, 1});
  auto renderer = RendererFor(world);
  CameraParams p = SmallCamera();
  CameraSensor clean(p, *renderer, 1);
  p.pixel_noise = 3.0;
  CameraSensor noisy_a(p, *renderer, 42), noisy_b(p, *renderer, 42), noisy_c(p, *renderer, 43);
  const Isometry3 T_base_camera = MakePose(0, 0, 1, 0, 0, 0) * T_body_optical();
  const Image ref = clean.Capture(0, Isometry3::Identity(), T_base_camera);
  const Image a = noisy_a.Capture(0, Isometry3::Identity(), T_base_camera);
  const Image b = noisy_b.Capture(0, Isometry3::Identity(), T_base_camera);
  const Image c = noisy_c.Capture(0, Isometry3::Identity(), T_base_camera);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_NE(a.rgb, c.rgb);
  double sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    if (ref.rgb[i] < 15 || ref.rgb[i] > 240) continue;  // clamping would shrink the spread
    const double d = static_cast<double>(a.rgb[i]) - ref.rgb[i];
    sum2 += d * d;
    ++n;
  }
  // Rounding adds 1/12 of a level squared.
  EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(9.0 + 1.0 / 12.0), 0.1);
}

TEST(CameraSensorTest, MountFollowsThePanTiltUnit) {
  CameraParams p = SmallCamera();
  PanTiltParams pt;
  pt.T_base_pantilt = MakePose(0.1, 0, 0.4, 0, 0, 0);
  p.T_base_camera = MakePose(0.05, 0, 0.1, 0, 0, 0) * T_body_optical();
  p.on_pan_tilt = false;
  EXPECT_TRUE(CameraMount(p, pt, 0.3, 0.2).isApprox(p.T_base_camera));
  p.on_pan_tilt = true;
  const Eigen::Isometry3d level = CameraMount(p, pt, 0.0, 0.0);
  EXPECT_TRUE(level.translation().isApprox(Eigen::Vector3d(0.15, 0, 0.5)));
  // Positive tilt pitches the view down: the optical axis (z) gains a negative base-z component.
  const Eigen::Isometry3d tilted = CameraMount(p, pt, 0.3, 0.0);
  EXPECT_NEAR(tilted.linear().col(2).z(), -std::sin(0.3), 1e-9);
  // Positive pan turns left: the optical axis gains a positive base-y component.
  const Eigen::Isometry3d panned = CameraMount(p, pt, 0.0, 0.4);
  EXPECT_NEAR(panned.linear().col(2).y(), std::sin(0.4), 1e-9);
}

}  // namespace
}  // namespace simloc::sim
