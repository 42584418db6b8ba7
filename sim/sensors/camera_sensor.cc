#include "sim/sensors/camera_sensor.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "localizer/common/input_error.h"
#include "sim/scene/render_scene.h"

namespace simloc::sim {

Eigen::Isometry3d T_body_optical() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // Optical x (right) = body -y, optical y (down) = body -z, optical z (forward) = body x.
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return T;
}

CameraIntrinsics CameraIntrinsicsFromParams(const CameraParams& p, const std::string& source) {
  auto fail = [&](const std::string& key, const std::string& reason) {
    throw InputError(source, 0, "camera." + key, reason);
  };
  if (p.width_px < 2 || p.width_px > 8192) fail("width", "must be 2..8192 pixels");
  if (p.height_px < 2 || p.height_px > 8192) fail("height", "must be 2..8192 pixels");
  CameraIntrinsics k;
  k.width_px = p.width_px;
  k.height_px = p.height_px;
  const bool explicit_focal = p.fx_px != 0 || p.fy_px != 0;
  if (explicit_focal) {
    if (!(p.fx_px > 0) || !std::isfinite(p.fx_px)) fail("fx", "must be positive");
    if (!(p.fy_px > 0) || !std::isfinite(p.fy_px)) fail("fy", "must be positive (give fx, fy, cx and cy together)");
    // A focal length below a tenth of a pixel per unit, or a field of view of more than ~179 deg, is not a
    // pinhole camera any more.
    if (p.fx_px < 0.01 * p.width_px || p.fy_px < 0.01 * p.height_px) fail("fx", "field of view too wide for a pinhole camera");
    k.fx_px = p.fx_px;
    k.fy_px = p.fy_px;
  } else {
    if (!(p.hfov_rad > 1e-3) || !(p.hfov_rad < std::numbers::pi * 170.0 / 180.0)) {
      fail("hfov_deg", "must be between 0 and 170 degrees");
    }
    k.fx_px = k.fy_px = 0.5 * p.width_px / std::tan(0.5 * p.hfov_rad);
  }
  const bool explicit_centre = p.cx_px != 0 || p.cy_px != 0;
  if (explicit_centre) {
    if (!(p.cx_px >= 0 && p.cx_px <= p.width_px - 1)) fail("cx", "principal point must lie inside the image");
    if (!(p.cy_px >= 0 && p.cy_px <= p.height_px - 1)) fail("cy", "principal point must lie inside the image");
    k.cx_px = p.cx_px;
    k.cy_px = p.cy_px;
  } else {
    k.cx_px = 0.5 * (p.width_px - 1);
    k.cy_px = 0.5 * (p.height_px - 1);
  }
  const double coeffs[5] = {p.k1, p.k2, p.p1, p.p2, p.k3};
  const char* names[5] = {"k1", "k2", "p1", "p2", "k3"};  // reported as camera.distortion
  for (int i = 0; i < 5; ++i) {
    if (!std::isfinite(coeffs[i]) || std::abs(coeffs[i]) > 10.0) fail("distortion", std::string(names[i]) + " out of range (|value| <= 10)");
  }
  if (!(p.pixel_noise >= 0) || p.pixel_noise > 100) fail("pixel_noise", "must be 0..100 (8-bit units)");
  if (!(p.rate_hz >= 0) || p.rate_hz > 1000) fail("rate_hz", "must be 0..1000");
  k.k1 = p.k1;
  k.k2 = p.k2;
  k.p1 = p.p1;
  k.p2 = p.p2;
  k.k3 = p.k3;
  return k;
}

render::CameraModel CameraModelFromIntrinsics(const CameraIntrinsics& k, double near_m, double far_m) {
  render::CameraModel c;
  c.width_px = k.width_px;
  c.height_px = k.height_px;
  c.fx_px = k.fx_px;
  c.fy_px = k.fy_px;
  c.cx_px = k.cx_px;
  c.cy_px = k.cy_px;
  c.near_m = near_m;
  c.far_m = far_m;
  return c;
}

Eigen::Isometry3d CameraMount(const CameraParams& camera, const PanTiltParams& pan_tilt, double tilt_rad,
                              double pan_rad) {
  if (!camera.on_pan_tilt) return camera.T_base_camera;
  Eigen::Isometry3d joints = Eigen::Isometry3d::Identity();
  joints.linear() = (Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
  return pan_tilt.T_base_pantilt * joints * camera.T_base_camera;
}

// The lens: for every output (distorted) pixel, where to sample the ideal image, which is rendered on a
// canvas large enough to contain all those positions.
struct CameraSensor::Lens {
  render::CameraModel ideal;  // enlarged canvas, same focal lengths
  cv::Mat map_x, map_y;       // CV_32F, output size
};

CameraSensor::CameraSensor(const CameraParams& params, render::Renderer& renderer, uint64_t seed,
                           const std::string& source)
    : params_(params),
      intrinsics_(CameraIntrinsicsFromParams(params, source)),
      renderer_(renderer),
      response_(CameraResponseFromParams(params), seed ^ 0xca3e5a11ULL) {
  CameraResponseFromParams(params).ValidateOrThrow(source);
  const CameraIntrinsics& k = intrinsics_;
  if (k.k1 == 0 && k.k2 == 0 && k.p1 == 0 && k.p2 == 0 && k.k3 == 0) return;
  lens_ = std::make_unique<Lens>();
  const cv::Matx33d K(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  const cv::Vec<double, 5> D(k.k1, k.k2, k.p1, k.p2, k.k3);
  std::vector<cv::Point2f> distorted;
  distorted.reserve(static_cast<std::size_t>(k.width_px) * k.height_px);
  for (int r = 0; r < k.height_px; ++r) {
    for (int c = 0; c < k.width_px; ++c) distorted.emplace_back(static_cast<float>(c), static_cast<float>(r));
  }
  std::vector<cv::Point2f> ideal;
  cv::undistortPoints(distorted, ideal, K, D, cv::noArray(), K,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 40, 1e-6));
  float min_x = 0, min_y = 0, max_x = static_cast<float>(k.width_px - 1), max_y = static_cast<float>(k.height_px - 1);
  for (const cv::Point2f& p : ideal) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw InputError(source, 0, "camera.distortion", "distortion is not invertible over the image");
    }
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
  const int pad_left = static_cast<int>(std::ceil(-min_x)) + 1, pad_top = static_cast<int>(std::ceil(-min_y)) + 1;
  const int width = static_cast<int>(std::ceil(max_x)) + pad_left + 2;
  const int height = static_cast<int>(std::ceil(max_y)) + pad_top + 2;
  if (width > 4 * k.width_px || height > 4 * k.height_px) {
    throw InputError(source, 0, "camera.distortion", "distortion too strong (the ideal view would exceed 4x the image)");
  }
  lens_->ideal = CameraModelFromIntrinsics(k);
  lens_->ideal.width_px = width;
  lens_->ideal.height_px = height;
  lens_->ideal.cx_px = k.cx_px + pad_left;
  lens_->ideal.cy_px = k.cy_px + pad_top;
  lens_->map_x.create(k.height_px, k.width_px, CV_32F);
  lens_->map_y.create(k.height_px, k.width_px, CV_32F);
  for (int r = 0; r < k.height_px; ++r) {
    for (int c = 0; c < k.width_px; ++c) {
      const cv::Point2f& p = ideal[static_cast<std::size_t>(r) * k.width_px + c];
      lens_->map_x.at<float>(r, c) = p.x + pad_left;
      lens_->map_y.at<float>(r, c) = p.y + pad_top;
    }
  }
}

CameraSensor::~CameraSensor() = default;

CameraResponseParams CameraResponseFromParams(const CameraParams& p) {
  CameraResponseParams r;
  r.read_noise = p.pixel_noise;
  r.shot_noise = p.shot_noise;
  r.auto_exposure = p.auto_exposure;
  r.target_mean = p.auto_exposure_target_mean;
  r.exposure_lag_s = p.auto_exposure_lag_s;
  r.min_exposure = p.auto_exposure_min;
  r.max_exposure = p.auto_exposure_max;
  r.motion_blur = p.motion_blur;
  r.exposure_time_s = p.motion_blur_exposure_time_s;
  r.blur_samples = p.motion_blur_samples;
  return r;
}

Image CameraSensor::Capture(double stamp_s, const Eigen::Isometry3d& T_world_base,
                            const Eigen::Isometry3d& T_base_camera, uint64_t request_id,
                            const std::optional<CameraMotion>& motion) {
  const Eigen::Isometry3d T_world_camera = T_world_base * T_base_camera;
  Image image;
  image.stamp_s = stamp_s;
  image.intrinsics = intrinsics_;
  image.T_base_camera = T_base_camera;
  image.request_id = request_id;
  const int w = intrinsics_.width_px, h = intrinsics_.height_px;
  if (!lens_) {
    render::RenderOutput out = renderer_.Render(CameraModelFromIntrinsics(intrinsics_), T_world_camera);
    image.rgb = std::move(out.rgb);
    image.depth_m = std::move(out.depth_m);
  } else {
    render::RenderOutput out = renderer_.Render(lens_->ideal, T_world_camera);
    const cv::Mat rgb_ideal(lens_->ideal.height_px, lens_->ideal.width_px, CV_8UC3, out.rgb.data());
    const cv::Mat depth_ideal(lens_->ideal.height_px, lens_->ideal.width_px, CV_32F, out.depth_m.data());
    image.rgb.resize(static_cast<std::size_t>(w) * h * 3);
    image.depth_m.resize(static_cast<std::size_t>(w) * h);
    cv::Mat rgb(h, w, CV_8UC3, image.rgb.data());
    cv::Mat depth(h, w, CV_32F, image.depth_m.data());
    cv::remap(rgb_ideal, rgb, lens_->map_x, lens_->map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    // Nearest neighbour: interpolating depth across an occlusion edge would invent surfaces in mid-air.
    cv::remap(depth_ideal, depth, lens_->map_x, lens_->map_y, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  }
  response_.Apply(stamp_s, intrinsics_, image.rgb, image.depth_m, motion);
  return image;
}

WorldCamera::WorldCamera(const WorldDescription& world, const CameraParams& params, uint64_t seed,
                         const std::string& source)
    : world_(world) {
  const CameraIntrinsics k = CameraIntrinsicsFromParams(params, source);  // validate before the heavy work
  renderer_ = render::MakeOsmesaRenderer({k.width_px, k.height_px, 2, 4096});
  renderer_->SetScene(BuildRenderScene(world));
  renderer_->SetLighting(RenderLightingFromWorld(world.lighting));
  sensor_ = std::make_unique<CameraSensor>(params, *renderer_, seed, source);
}

WorldCamera::~WorldCamera() = default;

void WorldCamera::SetTime(double t_s) {
  if (!world_.people.empty()) renderer_->SetNodePoses(PeopleNodePoses(world_, t_s));
}

}  // namespace simloc::sim
