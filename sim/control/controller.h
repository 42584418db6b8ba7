// Controllers that drive the robot in a scenario: a pure-pursuit waypoint follower, a timed velocity script,
// and stop-scan-go (follow the route, stop every N metres for one full tilt sweep, then go on). Each produces a
// body velocity (v, omega) within DriveLimits from the pose it is given (ground truth, or with `follow:
// estimate` what the robot knows: the runner passes the localizer's estimate carried forward by odometry). Specs are plain data parsed by sim/scenario.h; controllers hold only their progress.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "sim/robot/robot_description.h"

namespace simloc::sim {

struct RouteSpec {
  std::vector<Eigen::Vector2d> points_m;  // world frame (x, y); at least 2
  std::string path_name;                  // the world path it came from, empty for literal points
  double speed_mps = 0.6;
  bool loop = false;  // closed route: the last point joins the first
  int laps = 1;       // with loop: laps to drive, then done; 0 = until the scenario's duration ends
  double lookahead_m = 1.0;
  double goal_tolerance_m = 0.3;
};

struct VelocitySegment {
  double duration_s = 0.0;
  double v_mps = 0.0;
  double omega_rps = 0.0;
};

struct ControllerSpec {
  enum class Kind { kWaypoints, kVelocityScript, kStopScanGo };
  Kind kind = Kind::kWaypoints;
  RouteSpec route;                       // waypoints, stop_scan_go
  std::vector<VelocitySegment> script;   // velocity_script
  double every_m = 5.0;                  // stop_scan_go: distance between stops
  bool follow_estimate = false;          // steer on the localizer's estimate (scenario `follow: estimate`)
};

const char* ControllerKindName(ControllerSpec::Kind kind);

struct ControllerInput {
  double t_s = 0.0;
  double dt_s = 0.0;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  double speed_mps = 0.0;      // forward speed of the base, for knowing when a stop is complete
  bool scan_complete = false;  // stop_scan_go: the sweep requested by `scanning` has finished
};

struct ControllerOutput {
  double v_mps = 0.0;
  double omega_rps = 0.0;
  bool scanning = false;  // stop_scan_go: standing still and wants one full tilt sweep now
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControllerOutput Update(const ControllerInput& input) = 0;
  // The route (or script) is finished; a looping route with laps == 0 never is.
  virtual bool done() const = 0;
  // Distance driven along the route [m] (route progress, not odometry); 0 for scripts.
  virtual double route_progress_m() const { return 0.0; }
};

std::unique_ptr<Controller> MakeController(const ControllerSpec& spec, const DriveLimits& limits);

// Pure pursuit along a polyline, tracking its own arc-length progress so that a closed loop or a route that
// passes near itself never jumps ahead. Exposed for tests.
class PurePursuit final : public Controller {
 public:
  PurePursuit(const RouteSpec& route, const DriveLimits& limits);
  ControllerOutput Update(const ControllerInput& input) override;
  bool done() const override { return done_; }
  double route_progress_m() const override { return progress_m_; }
  double lap_length_m() const { return lap_length_m_; }
  // Point on the route at unwrapped arc length s (laps continue around a loop).
  Eigen::Vector2d PointAt(double s_m) const;

 private:
  double ProjectInWindow(const Eigen::Vector2d& p, double s_lo, double s_hi) const;
  double total_length_m() const;  // infinity when looping forever

  RouteSpec route_;
  DriveLimits limits_;
  std::vector<Eigen::Vector2d> pts_;  // closed routes repeat the first point at the end
  std::vector<double> cum_m_;        // arc length at each point
  double lap_length_m_ = 0.0;
  double progress_m_ = 0.0;
  double v_prev_mps_ = 0.0;
  bool done_ = false;
};

}  // namespace simloc::sim
