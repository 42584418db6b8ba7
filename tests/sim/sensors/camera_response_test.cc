// Camera response: auto exposure converges with its lag, noise grows with brightness and is seeded, motion
// blur smears along the image motion and leaves a still camera's image alone, bad parameters are rejected.
#include "sim/sensors/camera_response.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localizer/common/input_error.h"

namespace simloc::sim {
namespace {

constexpr int kW = 64, kH = 48;

CameraIntrinsics SmallCamera() {
  CameraIntrinsics k;
  k.width_px = kW;
  k.height_px = kH;
  k.fx_px = k.fy_px = 50.0;
  k.cx_px = (kW - 1) / 2.0;
  k.cy_px = (kH - 1) / 2.0;
  return k;
}

std::vector<uint8_t> Flat(uint8_t v) { return std::vector<uint8_t>(kW * kH * 3, v); }

double Mean(const std::vector<uint8_t>& rgb) {
  double s = 0;
  for (uint8_t v : rgb) s += v;
  return s / rgb.size();
}

double StdDev(const std::vector<uint8_t>& rgb) {
  const double m = Mean(rgb);
  double s = 0;
  for (uint8_t v : rgb) s += (v - m) * (v - m);
  return std::sqrt(s / rgb.size());
}

TEST(CameraResponseTest, AutoExposureBrightensADarkSceneWithALag) {
  CameraResponseParams p;
  p.auto_exposure = true;
  p.read_noise = 0;
  p.target_mean = 0.5;
  p.exposure_lag_s = 1.0;
  CameraResponse response(p, 1);
  const CameraIntrinsics k = SmallCamera();
  // A dark scene: display value 40 (linear 0.0246); the wanted exposure is 0.25 / 0.0246 = 10.2.
  std::vector<uint8_t> first = Flat(40);
  response.Apply(0.0, k, first, {}, std::nullopt);
  EXPECT_DOUBLE_EQ(response.exposure(), 1.0);  // the first image: no time to adapt yet
  EXPECT_NEAR(Mean(first), 40.0, 1e-9);
  std::vector<uint8_t> second = Flat(40);
  response.Apply(1.0, k, second, {}, std::nullopt);  // one time constant later: 1 - 1/e of the way in log
  const double wanted = 0.25 / std::pow(40.0 / 255.0, 2);
  EXPECT_NEAR(std::log(response.exposure()), (1 - std::exp(-1.0)) * std::log(wanted), 1e-6);
  EXPECT_GT(Mean(second), 40.0 * 1.5);
  for (int i = 2; i < 12; ++i) {
    std::vector<uint8_t> img = Flat(40);
    response.Apply(static_cast<double>(i), k, img, {}, std::nullopt);
    if (i == 11) {
      EXPECT_NEAR(Mean(img), 0.5 * 255.0, 2.0);  // converged to the target brightness
    }
  }
}

TEST(CameraResponseTest, ExposureIsClampedAndBrightPixelsClip) {
  CameraResponseParams p;
  p.auto_exposure = true;
  p.read_noise = 0;
  p.exposure_lag_s = 0;  // no lag: follows at once
  p.max_exposure = 4.0;
  CameraResponse response(p, 1);
  std::vector<uint8_t> img = Flat(10);
  img[0] = 200;
  response.Apply(0.0, SmallCamera(), img, {}, std::nullopt);
  EXPECT_DOUBLE_EQ(response.exposure(), 4.0);
  EXPECT_EQ(img[3], 20);   // sqrt(4) = 2x on display values
  EXPECT_EQ(img[0], 255);  // clipped
}

TEST(CameraResponseTest, ShotNoiseGrowsWithBrightnessAndIsSeeded) {
  CameraResponseParams p;
  p.read_noise = 1.0;
  p.shot_noise = 0.5;
  const CameraIntrinsics k = SmallCamera();
  auto noisy = [&](uint8_t v, uint64_t seed) {
    CameraResponse response(p, seed);
    std::vector<uint8_t> img = Flat(v);
    response.Apply(0.0, k, img, {}, std::nullopt);
    return img;
  };
  const double dark = StdDev(noisy(20, 3)), bright = StdDev(noisy(200, 3));
  EXPECT_NEAR(dark, std::sqrt(1.0 + 0.5 * 20), 0.4);
  EXPECT_NEAR(bright, std::sqrt(1.0 + 0.5 * 200), 0.8);
  EXPECT_EQ(noisy(100, 3), noisy(100, 3));
  EXPECT_NE(noisy(100, 3), noisy(100, 4));
}

TEST(CameraResponseTest, MotionBlurSmearsAlongTheImageMotionOnly) {
  CameraResponseParams p;
  p.read_noise = 0;
  p.motion_blur = true;
  p.exposure_time_s = 0.05;
  p.blur_samples = 8;
  const CameraIntrinsics k = SmallCamera();
  // A bright vertical line on black, everything 2 m away.
  std::vector<uint8_t> line = Flat(0);
  for (int r = 0; r < kH; ++r)
    for (int c = 0; c < 3; ++c) line[(r * kW + 32) * 3 + c] = 255;
  const std::vector<float> depth(kW * kH, 2.0f);
  CameraResponse response(p, 1);
  std::vector<uint8_t> still = line;
  response.Apply(0.0, k, still, depth, CameraMotion{});
  EXPECT_EQ(still, line);  // no motion, no blur
  // Sideways at 8 m/s (optical x): over 50 ms the scene moves 0.4 m at 2 m = 10 px.
  CameraMotion sideways;
  sideways.linear_mps = {8.0, 0.0, 0.0};
  std::vector<uint8_t> moved = line;
  response.Apply(0.1, k, moved, depth, sideways);
  auto at = [&](const std::vector<uint8_t>& img, int r, int c) { return img[(r * kW + c) * 3]; };
  EXPECT_LT(at(moved, 24, 32), 100);  // the line is spread out
  int lit = 0;
  for (int c = 0; c < kW; ++c) lit += at(moved, 24, c) > 10;
  EXPECT_GE(lit, 8);
  // The smear runs along the rows, not down the columns: every row looks the same.
  EXPECT_GT(at(moved, 24, 28), 10);
  for (int r = 1; r < kH - 1; ++r) EXPECT_NEAR(at(moved, r, 28), at(moved, 24, 28), 1);
}

TEST(CameraResponseTest, MotionFromBaseAddsTheLeverArm) {
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  T_base_camera.translation() = Eigen::Vector3d(0.5, 0, 0);
  T_base_camera.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical z = base x
  // Turning on the spot at 1 rad/s: the camera 0.5 m ahead moves left (base +y) at 0.5 m/s = optical -x.
  const CameraMotion m = CameraMotionFromBase(Eigen::Isometry3d::Identity(), T_base_camera, Eigen::Vector3d::Zero(),
                                              Eigen::Vector3d(0, 0, 1));
  EXPECT_NEAR(m.linear_mps.x(), -0.5, 1e-12);
  EXPECT_NEAR(m.linear_mps.z(), 0.0, 1e-12);
  EXPECT_NEAR(m.angular_rps.y(), -1.0, 1e-12);  // base z up = optical -y
}

TEST(CameraResponseTest, RejectsImpossibleParameters) {
  auto expect_key = [](CameraResponseParams p, const std::string& key) {
    try {
      p.ValidateOrThrow("robot.yaml");
      FAIL() << "expected InputError for " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_EQ(e.file(), "robot.yaml");
    }
  };
  CameraResponseParams p;
  EXPECT_NO_THROW(p.ValidateOrThrow());
  p.target_mean = 1.5;
  expect_key(p, "camera.auto_exposure.target_mean");
  p = {};
  p.min_exposure = 2;
  p.max_exposure = 1;
  expect_key(p, "camera.auto_exposure.max_exposure");
  p = {};
  p.shot_noise = -1;
  expect_key(p, "camera.shot_noise");
  p = {};
  p.blur_samples = 1;
  expect_key(p, "camera.motion_blur.samples");
}

}  // namespace
}  // namespace simloc::sim
