// The localizer's input and output contract: plain sensor messages in, pose estimate and sensing requests out.
// Nothing here knows about the simulator; a real robot driver could fill the same structs. Every message is
// stamped with the time it was taken (seconds, simulation or robot clock) and names the frame it is in.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

namespace simloc {

// One 2-D scan of the tilting laser. Beam i points at angles_rad[i] about the laser's z axis, in the laser's
// x-y plane (x forward). T_base_laser is the laser pose in the base frame at the moment of the scan, already
// including the pan and tilt encoder readings; tilt_rad and pan_rad are those readings themselves.
struct LaserScan {
  double stamp_s = 0.0;
  std::vector<float> angles_rad;
  std::vector<float> ranges_m;     // max_range_m where max_range[i] is set
  // Per beam: kBeamHit, kBeamNoReturn (nothing within max_range_m: evidence of free space) or kBeamInvalid (a
  // dropout or a sensor error: no evidence at all). Code that only asks "is there a range?" may test it as a
  // bool; a measurement model must tell the two non-zero values apart.
  std::vector<uint8_t> max_range;
  static constexpr uint8_t kBeamHit = 0;
  static constexpr uint8_t kBeamNoReturn = 1;
  static constexpr uint8_t kBeamInvalid = 2;
  double max_range_m = 80.0;
  double tilt_rad = 0.0;  // encoder reading; positive tilts the beam plane down (pitch about the laser's y axis)
  double pan_rad = 0.0;   // encoder reading; positive turns left (yaw)
  Eigen::Isometry3d T_base_laser = Eigen::Isometry3d::Identity();
  // The SensingRequest::id the pan/tilt unit was executing when the scan was taken (0: none).
  uint64_t request_id = 0;
  // Which half-sweep of the tilt the scan belongs to (one number per run from one end to the other, increasing);
  // -1 when the tilt is not sweeping. A change of index means the previous half-sweep is complete.
  int sweep_index = -1;
};

// IMU sample in the IMU (= base) frame.
struct Imu {
  double stamp_s = 0.0;
  Eigen::Vector3d angular_velocity_rps = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_acceleration_mps2 = Eigen::Vector3d::Zero();  // specific force, +9.81 z at rest
  double roll_rad = 0.0;   // absolute attitude from the IMU's own filter
  double pitch_rad = 0.0;
};

// Wheel odometry: the dead-reckoned planar pose of the base in the odometry frame (z, roll, pitch are zero),
// integrated from the wheel encoders, plus the velocities it measured. Increments between two messages are
// T_odom_base(prev)^-1 * T_odom_base(now).
struct Odometry {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
  double v_mps = 0.0;
  double omega_rps = 0.0;
};

struct CameraIntrinsics {
  int width_px = 720;
  int height_px = 576;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  // Radial-tangential (plumb bob) distortion, OpenCV order k1 k2 p1 p2 k3.
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
};

// One camera image. rgb is row-major, top row first, 3 bytes per pixel. depth_m (optional, may be empty) is
// the metric z-depth along the optical axis per pixel, 0 where nothing was hit. The camera frame is the
// optical frame: z forward, x right, y down.
struct Image {
  double stamp_s = 0.0;
  CameraIntrinsics intrinsics;
  std::vector<uint8_t> rgb;
  std::vector<float> depth_m;
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  uint64_t request_id = 0;  // the SensingRequest::id that asked for this image (0: a periodic capture)
};

// What the localizer itself believes of its estimate, from its own data (never from ground truth):
// kTracking: the scans are explained as the model expects and the particles agree; kUncertain: several
// hypotheses or a wide spread (a global start, a symmetric place); kLost: the scans are not explained by the
// map at the estimate (a wrong map, a kidnapped robot). Thresholds: docs/localizer.md.
enum class EstimateStatus { kTracking, kUncertain, kLost };
const char* EstimateStatusName(EstimateStatus status);  // "tracking", "uncertain", "lost"

struct PoseEstimate {
  double stamp_s = 0.0;
  bool valid = false;
  EstimateStatus status = EstimateStatus::kUncertain;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  // Order x, y, z, roll, pitch, yaw (metres, radians).
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
};

// Back and forth between two tilts, first towards to_rad.
struct TiltSweep {
  double from_rad = 0.0;
  double to_rad = 0.0;
  double rate_rps = 0.0;
  int passes = -1;  // endpoint arrivals before the unit stops (2: to `to` and back); -1: until the next request
  bool operator==(const TiltSweep&) const = default;
};

// What the localizer wants the robot to sense next. One request can ask for several things at once: a sweep of
// the tilt, the tilt to hold (after the sweep when there is one, else at once) and one image. The robot acts
// on a request once, when its id is new, and stamps the data it produced while executing it with that id
// (LaserScan::request_id, Image::request_id), so the localizer knows which data answer which request.
struct SensingRequest {
  // 0: no request (nothing is done). Otherwise unique and increasing per new decision of one localizer; a
  // standing request keeps its id, so the actuator is not restarted.
  uint64_t id = 0;
  std::optional<double> tilt_rad;  // hold this tilt [rad]
  std::optional<TiltSweep> sweep;
  bool capture_image = false;      // take one image for this request
  // Same content, whatever the id.
  bool SameAsk(const SensingRequest& other) const {
    return tilt_rad == other.tilt_rad && sweep == other.sweep && capture_image == other.capture_image;
  }
};

}  // namespace simloc
