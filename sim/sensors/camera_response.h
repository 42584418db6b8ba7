// Camera response: what the camera electronics do to the rendered (ideal) picture. Auto exposure that adapts
// to the scene's brightness with a lag, sensor noise that grows with brightness and gain (shot + read noise),
// and motion blur from the camera's motion during the exposure (depth-aware, in image space). Seeded; the
// same captures with the same seed give the same bytes. Used by CameraSensor after rendering.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "localizer/common/messages.h"

namespace simloc::sim {

struct CameraResponseParams {
  // Auto exposure: the exposure (a linear gain on the scene's light) is steered so the mean image brightness
  // (display values 0..1) approaches target_mean, following the wanted exposure with time constant
  // exposure_lag_s (in log space). Off: a fixed exposure of 1.
  bool auto_exposure = false;
  double target_mean = 0.45;
  double exposure_lag_s = 0.6;
  double min_exposure = 0.25;
  double max_exposure = 16.0;
  // Noise, in 8-bit units: sigma^2 = read_noise^2 * exposure + shot_noise * value (value after exposure).
  double read_noise = 2.0;
  double shot_noise = 0.0;
  // Motion blur: the exposure lasts exposure_time_s before the stamp; blur_samples sub-positions are averaged.
  bool motion_blur = false;
  double exposure_time_s = 0.02;
  int blur_samples = 5;

  // Throws InputError(source, 0, "camera.<key>", ...) for impossible values.
  void ValidateOrThrow(const std::string& source = "robot") const;
};

// Velocity of the camera's optical frame, in the optical frame (x right, y down, z forward).
struct CameraMotion {
  Eigen::Vector3d linear_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_rps = Eigen::Vector3d::Zero();
};

// The optical frame's velocity from the base's world-frame velocity (of the base origin) and the mount.
CameraMotion CameraMotionFromBase(const Eigen::Isometry3d& T_world_base, const Eigen::Isometry3d& T_base_camera,
                                  const Eigen::Vector3d& linear_world_mps, const Eigen::Vector3d& angular_world_rps);

// Applies blur, exposure and noise, in that order, to an image with depth (depth 0 = infinitely far). State:
// the current exposure and the time of the last image. Not thread-safe.
class CameraResponse {
 public:
  // seed: the generator of the noise, used as given.
  CameraResponse(const CameraResponseParams& params, uint64_t seed);

  // rgb: 3 bytes per pixel, display values (gamma 2), modified in place; depth_m may be empty (no blur then).
  void Apply(double stamp_s, const CameraIntrinsics& intrinsics, std::vector<uint8_t>& rgb,
             const std::vector<float>& depth_m, const std::optional<CameraMotion>& motion);

  double exposure() const { return exposure_; }  // the exposure used for the last image

 private:
  CameraResponseParams params_;
  std::mt19937_64 rng_;
  double exposure_ = 1.0;
  std::optional<double> last_stamp_s_;
};

}  // namespace simloc::sim
