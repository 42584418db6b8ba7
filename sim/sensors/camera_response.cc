#include "sim/sensors/camera_response.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "localizer/common/input_error.h"

namespace simloc::sim {

void CameraResponseParams::ValidateOrThrow(const std::string& source) const {
  auto fail = [&](const std::string& key, const std::string& reason) {
    throw InputError(source, 0, "camera." + key, reason);
  };
  if (!(target_mean > 0.01 && target_mean < 0.99)) fail("auto_exposure.target_mean", "must be in (0.01, 0.99)");
  if (!(exposure_lag_s >= 0 && exposure_lag_s <= 60)) fail("auto_exposure.lag_s", "must be 0..60 s");
  if (!(min_exposure > 0 && max_exposure >= min_exposure && max_exposure <= 1e4)) {
    fail("auto_exposure.max_exposure", "need 0 < min_exposure <= max_exposure <= 10000");
  }
  if (!(read_noise >= 0 && read_noise <= 100)) fail("pixel_noise", "must be 0..100 (8-bit units)");
  if (!(shot_noise >= 0 && shot_noise <= 100)) fail("shot_noise", "must be 0..100");
  if (!(exposure_time_s > 0 && exposure_time_s <= 1)) fail("motion_blur.exposure_time_s", "must be in (0, 1] s");
  if (blur_samples < 2 || blur_samples > 32) fail("motion_blur.samples", "must be 2..32");
}

CameraMotion CameraMotionFromBase(const Eigen::Isometry3d& T_world_base, const Eigen::Isometry3d& T_base_camera,
                                  const Eigen::Vector3d& linear_world_mps, const Eigen::Vector3d& angular_world_rps) {
  const Eigen::Isometry3d T_world_camera = T_world_base * T_base_camera;
  const Eigen::Vector3d lever_world = T_world_camera.translation() - T_world_base.translation();
  const Eigen::Vector3d v_world = linear_world_mps + angular_world_rps.cross(lever_world);
  const Eigen::Matrix3d R_camera_world = T_world_camera.linear().transpose();
  return {R_camera_world * v_world, R_camera_world * angular_world_rps};
}

CameraResponse::CameraResponse(const CameraResponseParams& params, uint64_t seed)
    : params_(params), rng_(seed) {}

namespace {

// Average of blur_samples remaps of the image along where each pixel's scene point was during the exposure.
void MotionBlur(const CameraResponseParams& p, const CameraIntrinsics& k, std::vector<uint8_t>& rgb,
                const std::vector<float>& depth_m, const CameraMotion& motion) {
  const int w = k.width_px, h = k.height_px;
  cv::Mat src(h, w, CV_8UC3, rgb.data());
  cv::Mat src_copy = src.clone();
  cv::Mat sum(h, w, CV_32FC3, cv::Scalar::all(0));
  cv::Mat map_x(h, w, CV_32F), map_y(h, w, CV_32F), tap;
  const int n = p.blur_samples;
  for (int s = 0; s < n; ++s) {
    const double dt = p.exposure_time_s * s / (n - 1);  // seconds before the stamp
    // A static point X (camera frame at the stamp) was at X + dt * (v + w x X) in the camera frame dt earlier
    // (to first order), since dX/dt = -v - w x X.
    for (int r = 0; r < h; ++r) {
      float* mx = map_x.ptr<float>(r);
      float* my = map_y.ptr<float>(r);
      for (int c = 0; c < w; ++c) {
        const float d = depth_m[static_cast<std::size_t>(r) * w + c];
        const Eigen::Vector3d ray((c - k.cx_px) / k.fx_px, (r - k.cy_px) / k.fy_px, 1.0);
        Eigen::Vector3d X_prev;
        if (d > 0) {
          const Eigen::Vector3d X = ray * d;
          X_prev = X + dt * (motion.linear_mps + motion.angular_rps.cross(X));
        } else {
          X_prev = ray + dt * motion.angular_rps.cross(ray);  // at infinity only the rotation moves it
        }
        if (X_prev.z() <= 1e-6) {
          mx[c] = static_cast<float>(c);
          my[c] = static_cast<float>(r);
          continue;
        }
        mx[c] = static_cast<float>(k.fx_px * X_prev.x() / X_prev.z() + k.cx_px);
        my[c] = static_cast<float>(k.fy_px * X_prev.y() / X_prev.z() + k.cy_px);
      }
    }
    cv::remap(src_copy, tap, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::accumulate(tap, sum);
  }
  sum.convertTo(src, CV_8UC3, 1.0 / n);
}

}  // namespace

void CameraResponse::Apply(double stamp_s, const CameraIntrinsics& k, std::vector<uint8_t>& rgb,
                           const std::vector<float>& depth_m, const std::optional<CameraMotion>& motion) {
  const std::size_t pixels = static_cast<std::size_t>(k.width_px) * k.height_px;
  if (rgb.size() != pixels * 3) return;
  if (params_.motion_blur && motion && depth_m.size() == pixels) MotionBlur(params_, k, rgb, depth_m, *motion);

  if (params_.auto_exposure) {
    // Meter the scene as it arrives (before this frame's gain): the mean display value, in linear light.
    double sum = 0;
    for (std::size_t i = 0; i < rgb.size(); i += 3) {
      const double y = (0.299 * rgb[i] + 0.587 * rgb[i + 1] + 0.114 * rgb[i + 2]) / 255.0;
      sum += y * y;
    }
    const double scene_linear = std::max(sum / pixels, 1e-6);
    const double target_linear = params_.target_mean * params_.target_mean;
    const double wanted = std::clamp(target_linear / scene_linear, params_.min_exposure, params_.max_exposure);
    if (!last_stamp_s_ || params_.exposure_lag_s <= 0) {
      // The first image: the camera starts at exposure 1 and has had no time to adapt, unless there is no lag.
      exposure_ = params_.exposure_lag_s <= 0 ? wanted : std::clamp(1.0, params_.min_exposure, params_.max_exposure);
    } else {
      const double dt = std::max(stamp_s - *last_stamp_s_, 0.0);
      const double a = 1.0 - std::exp(-dt / params_.exposure_lag_s);
      exposure_ = std::exp(std::log(exposure_) + a * (std::log(wanted) - std::log(exposure_)));
    }
    last_stamp_s_ = stamp_s;
    // Display values are sqrt(linear): a linear gain E scales them by sqrt(E), then they clip at white.
    const double g = std::sqrt(exposure_);
    std::array<uint8_t, 256> lut;
    for (int v = 0; v < 256; ++v) lut[v] = static_cast<uint8_t>(std::clamp(std::lround(v * g), 0L, 255L));
    for (uint8_t& v : rgb) v = lut[v];
  }

  if (params_.read_noise > 0 || params_.shot_noise > 0) {
    const double read_var = params_.read_noise * params_.read_noise * exposure_;
    std::array<float, 256> sigma;
    for (int v = 0; v < 256; ++v) sigma[v] = static_cast<float>(std::sqrt(read_var + params_.shot_noise * v));
    std::normal_distribution<float> unit(0.0f, 1.0f);
    for (uint8_t& v : rgb) {
      const float x = static_cast<float>(v) + sigma[v] * unit(rng_);
      v = static_cast<uint8_t>(std::clamp(std::lround(x), 0L, 255L));
    }
  }
}

}  // namespace simloc::sim
