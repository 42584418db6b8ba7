// ScenarioRunner: the closed loop of ../shared/DESIGN.md section 2, one physics tick at a time. Each tick the
// controller sets the wheel command, Bullet steps, the pan/tilt unit moves, and the sensors due at this tick
// (exact integer-tick schedule: sample k of a sensor at rate r fires at the first tick n with n / f >= k / r,
// computed from k, so there is no float drift) produce messages stamped with the tick time n / f. Messages go
// to the optional Localizer (odometry, IMU, then the scan) and to every sink; the localizer's SensingRequest
// drives the pan/tilt unit when pan_tilt.mode is `localizer`, and its Estimate() is recorded after each scan.
// Ground truth goes to the sinks at a fixed rate and at every scan time.
// The camera (when the robot's is enabled and it has a rate or a localizer that may ask for pictures) renders
// through its own off-screen renderer, created on the first capture so laser-only runs never open one: at
// camera.rate_hz on the same exact tick schedule, and once per localizer request with capture_image. Images go to the
// localizer (OnImage) and the sinks; they never change any other sensor's output or the robot's motion.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "localizer/common/localizer.h"
#include "localizer/common/messages.h"
#include "sim/scenario/run_sink.h"
#include "sim/scenario/scenario.h"

namespace simloc::sim {

class PhysicsWorld;
class PanTiltUnit;

// Seed of one random stream (a sensor, the world noise, ...) from the scenario seed and a fixed stream name,
// so adding a stream never changes another's numbers. SplitMix64 over seed ^ FNV-1a(name).
uint64_t DeriveSeed(uint64_t scenario_seed, std::string_view stream_name);

struct RunnerParams {
  double groundtruth_hz = 50.0;
  int laser_threads = 1;                  // OpenMP threads for the beams; results do not depend on it
  // Steer on what the robot knows instead of ground truth: the localizer's last valid estimate carried forward
  // by wheel odometry, and dead reckoning from the start pose before the first valid one. True forces it; the
  // scenario's `controller: {follow: estimate}` turns it on as well.
  bool controller_uses_estimate = false;
};

struct RunStats {
  int64_t steps = 0;
  double setup_wall_s = 0.0;  // building the physics world (with settling) and the ray caster; not in wall_time_s
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double physics_wall_s = 0.0;
  double laser_wall_s = 0.0;
  double localizer_wall_s = 0.0;
  int64_t scans = 0;
  int64_t suppressed_scans = 0;  // scans a silent laser outage (Scenario::events) did not deliver
  int64_t imu_samples = 0;
  int64_t odometry_samples = 0;
  int64_t rays = 0;
  int64_t obstacle_contact_steps = 0;
  int64_t person_contact_steps = 0;  // steps in which the chassis touched a walking person
  int64_t images = 0;                  // camera images delivered (periodic and requested)
  int64_t requested_images = 0;        // of which taken for a localizer request (capture_image)
  int64_t ignored_image_requests = 0;  // image requests (one per request id) while the robot's camera is disabled
  double camera_wall_s = 0.0;          // rendering, lens and noise, and the renderer's creation
  double route_progress_m = 0.0;
  bool route_done = false;

  double other_wall_s() const {
    return wall_time_s - physics_wall_s - laser_wall_s - localizer_wall_s - camera_wall_s;
  }
  double real_time_factor() const { return wall_time_s > 0 ? sim_time_s / wall_time_s : 0.0; }
  double laser_rays_per_s() const { return laser_wall_s > 0 ? rays / laser_wall_s : 0.0; }
};

class ScenarioRunner {
 public:
  // `scenario` and `localizer` must outlive the runner. The physics world is built (and settled) here.
  explicit ScenarioRunner(const Scenario& scenario, Localizer* localizer = nullptr, RunnerParams params = {});
  ~ScenarioRunner();
  ScenarioRunner(const ScenarioRunner&) = delete;
  ScenarioRunner& operator=(const ScenarioRunner&) = delete;

  void AddSink(RunSink* sink);

  // One physics tick (the first call also emits the samples due at t = 0). False once the scenario is over:
  // duration_s reached or the route finished.
  bool Step();
  // Steps to the end; `progress` (optional) is called about every simulated second.
  const RunStats& Run(const std::function<void(const RunStats&)>& progress = {});

  const RunStats& stats() const { return stats_; }
  double time_s() const;
  bool finished() const { return finished_; }
  const PhysicsWorld& physics() const;
  const PanTiltUnit& pan_tilt() const;
  const Eigen::Isometry3d& T_world_odom() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RunStats stats_;
  bool finished_ = false;
};

}  // namespace simloc::sim
