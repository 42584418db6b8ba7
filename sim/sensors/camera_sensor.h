// CameraSensor: the robot's camera. Renders the world through render::Renderer from the optical frame's pose,
// then applies the lens (radial-tangential distortion, by remapping an ideal image rendered with a wider
// canvas so no borders go black) and the camera response (sim/sensors/camera_response.h: motion blur, auto
// exposure with a lag, shot and read noise) from its own seeded generator. Captures at a fixed
// rate and/or on request (the scenario runner schedules it). Produces simloc::Image.
//
// Frames: CameraParams::T_base_camera is the OPTICAL frame (z forward, x right, y down). When the camera sits
// on the pan/tilt unit, that transform is taken relative to the unit's head, T_base_pantilt * Rz(pan) *
// Ry(tilt) * T_head_camera, the same pan/tilt convention as the laser.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "localizer/common/messages.h"
#include "render/renderer.h"
#include "sim/robot/robot_description.h"
#include "sim/sensors/camera_response.h"
#include "sim/world/world_description.h"

namespace simloc::sim {

// Rotation from a REP-103 body frame (x forward, y left, z up) to the optical frame at the same place.
Eigen::Isometry3d T_body_optical();

// Intrinsics from CameraParams: fx/fy/cx/cy when given, else from the resolution and hfov with square
// pixels and the principal point at the image centre ((W - 1) / 2 in the pixel-centre convention of
// render/renderer.h). Throws InputError(source, 0, "camera.<key>", ...) for impossible values, with the
// robot file's key names (camera.width, camera.fx, camera.hfov_deg, camera.distortion, ...).
CameraIntrinsics CameraIntrinsicsFromParams(const CameraParams& params, const std::string& source = "robot");

// The renderer's pinhole model for the given (ideal, undistorted) intrinsics.
render::CameraModel CameraModelFromIntrinsics(const CameraIntrinsics& intrinsics, double near_m = 0.05,
                                              double far_m = 500.0);

// The camera response's parameters from the camera's (validated by CameraSensor's constructor).
CameraResponseParams CameraResponseFromParams(const CameraParams& params);

// Pose of the optical frame in the base frame for the current pan/tilt encoder angles.
Eigen::Isometry3d CameraMount(const CameraParams& camera, const PanTiltParams& pan_tilt, double tilt_rad,
                              double pan_rad);

class CameraSensor {
 public:
  // `renderer` must already hold the world's scene and lighting, and outlive the sensor.
  CameraSensor(const CameraParams& params, render::Renderer& renderer, uint64_t seed,
               const std::string& source = "robot");
  ~CameraSensor();
  CameraSensor(const CameraSensor&) = delete;
  CameraSensor& operator=(const CameraSensor&) = delete;

  // Renders one image. T_base_camera: optical frame in the base frame. request_id: the SensingRequest::id the
  // image answers (0: a periodic capture), stamped into the image. When to capture (at rate_hz, on a localizer
  // request) is the scenario runner's decision, on its one tick schedule (sim/scenario/tick_schedule.h).
  // motion: the optical frame's velocity during the exposure (for motion blur; none: a still camera).
  Image Capture(double stamp_s, const Eigen::Isometry3d& T_world_base, const Eigen::Isometry3d& T_base_camera,
                uint64_t request_id = 0, const std::optional<CameraMotion>& motion = std::nullopt);

  double exposure() const { return response_.exposure(); }  // of the last image (1 without auto exposure)

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const CameraParams& params() const { return params_; }

 private:
  struct Lens;
  CameraParams params_;
  CameraIntrinsics intrinsics_;
  render::Renderer& renderer_;
  CameraResponse response_;
  std::unique_ptr<Lens> lens_;  // null when there is no distortion
};

// A camera with its own off-screen renderer holding the world's scene and light: everything a scenario runner
// needs to take pictures (construct once per run; scene upload takes ~0.5 s on the campus). `world` must outlive it.
class WorldCamera {
 public:
  WorldCamera(const WorldDescription& world, const CameraParams& params, uint64_t seed,
              const std::string& source = "robot");
  ~WorldCamera();
  WorldCamera(const WorldCamera&) = delete;
  WorldCamera& operator=(const WorldCamera&) = delete;

  CameraSensor& sensor() { return *sensor_; }
  render::Renderer& renderer() { return *renderer_; }
  // Puts the world's walking people where they are at sim time t_s for the next captures (no-op without people).
  void SetTime(double t_s);

 private:
  const WorldDescription& world_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<CameraSensor> sensor_;
};

}  // namespace simloc::sim
