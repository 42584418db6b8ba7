// The closed loop: controller -> physics -> pan/tilt -> sensors -> localizer and sinks, at the physics rate.
#include "sim/scenario/scenario_runner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include "localizer/common/pose.h"
#include "sim/sensors/camera_sensor.h"
#include "sim/sensors/imu_sensor.h"
#include "sim/sensors/laser_scanner.h"
#include "sim/sensors/pan_tilt_unit.h"
#include "sim/physics/physics_world.h"
#include "sim/scenario/tick_schedule.h"
#include "sim/sensors/wheel_odometry.h"
#include "sim/world/walking_people.h"
#include "sim/world/world_raycaster.h"

namespace simloc::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

double YawOf(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d x = T.linear().col(0);
  return std::atan2(x.y(), x.x());
}

}  // namespace

uint64_t DeriveSeed(uint64_t scenario_seed, std::string_view stream_name) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : stream_name) {
    h ^= c;
    h *= 1099511628211ull;
  }
  uint64_t z = scenario_seed ^ h;  // SplitMix64 finaliser: decorrelates nearby seeds
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

struct ScenarioRunner::Impl {
  Impl(const Scenario& s, Localizer* loc, RunnerParams p)
      : scenario(s),
        localizer(loc),
        params(p),
        physics(s.world, s.robot, s.T_world_base_start, s.physics_hz),
        raycaster(s.world),
        pan_tilt(s.robot.pan_tilt, DeriveSeed(s.seed, "pan_tilt"), s.pan_tilt.tilt_rad, 0.0),
        laser(s.robot.laser, DeriveSeed(s.seed, "laser"), p.laser_threads),
        imu(s.robot.imu, DeriveSeed(s.seed, "imu")),
        odometry(s.robot.odometry, s.robot.wheels, DeriveSeed(s.seed, "odometry")),
        controller(MakeController(s.controller, s.robot.limits)),
        laser_schedule(s.robot.laser.rate_hz, s.physics_hz),
        imu_schedule(s.robot.imu.rate_hz, s.physics_hz),
        odometry_schedule(s.robot.odometry.rate_hz, s.physics_hz),
        groundtruth_schedule(p.groundtruth_hz, s.physics_hz),
        camera_wanted(s.robot.camera.enabled && (s.robot.camera.rate_hz > 0 || loc != nullptr)),
        camera_schedule(camera_wanted ? s.robot.camera.rate_hz : 0.0, s.physics_hz),
        follow_estimate(p.controller_uses_estimate || s.controller.follow_estimate),
        end_tick(std::llround(s.duration_s * s.physics_hz)) {
    // Bad camera parameters are input errors before the run, not in the middle of it.
    if (camera_wanted) CameraIntrinsicsFromParams(s.robot.camera, CameraSource());
    const Eigen::Isometry3d T0 = physics.T_world_base();
    T_world_odom = MakePose(T0.translation().x(), T0.translation().y(), T0.translation().z(), 0.0, 0.0, YawOf(T0));
    switch (s.pan_tilt.mode) {
      case PanTiltSpec::Mode::kFixed:
      case PanTiltSpec::Mode::kLocalizer: pan_tilt.CommandTilt(s.pan_tilt.tilt_rad); break;
      case PanTiltSpec::Mode::kSweep:
        if (s.controller.kind == ControllerSpec::Kind::kStopScanGo) {
          pan_tilt.CommandTilt(s.pan_tilt.sweep_from_rad);
        } else {
          pan_tilt.CommandTiltSweep(s.pan_tilt.sweep_from_rad, s.pan_tilt.sweep_to_rad, s.pan_tilt.rate_rps);
        }
        break;
    }
  }

  double TickTime(int64_t t) const { return static_cast<double>(t) / scenario.physics_hz; }

  void EmitGroundTruth(double stamp_s) {
    if (last_groundtruth_tick == tick) return;
    last_groundtruth_tick = tick;
    const Eigen::Isometry3d T = physics.T_world_base();
    for (RunSink* sink : sinks) sink->OnGroundTruth(stamp_s, T);
  }

  std::string CameraSource() const {
    return scenario.robot.source.empty() ? std::string("robot") : scenario.robot.source;
  }

  // Renders the camera at the current tick from the true pose and hands the image to the localizer and sinks.
  // request_id: the localizer request it answers (0: periodic).
  void CaptureImage(RunStats& stats, uint64_t request_id = 0) {
    const Clock::time_point t0 = Clock::now();
    if (!camera) {
      camera = std::make_unique<WorldCamera>(scenario.world, scenario.robot.camera, DeriveSeed(scenario.seed, "camera"),
                                             CameraSource());
    }
    // The true joint angles: the camera has no encoder stream of its own, and reading the laser's encoders here
    // would shift their noise sequence.
    const PanTiltState& joints = pan_tilt.state();
    const Eigen::Isometry3d T_base_camera =
        CameraMount(scenario.robot.camera, scenario.robot.pan_tilt, joints.tilt_rad, joints.pan_rad);
    const Eigen::Isometry3d T_world_base = physics.T_world_base();
    // The true velocity, for motion blur (used only when the camera has it on).
    const CameraMotion motion = CameraMotionFromBase(T_world_base, T_base_camera, physics.linear_velocity_world_mps(),
                                                     physics.angular_velocity_world_rps());
    camera->SetTime(TickTime(tick));  // the walking people where they are now
    Image image = camera->sensor().Capture(TickTime(tick), T_world_base, T_base_camera, request_id, motion);
    ApplyCameraFaults(TickTime(tick), image);
    stats.camera_wall_s += Seconds(Clock::now() - t0);
    ++stats.images;
    last_image_tick = tick;
    const Eigen::Isometry3d T_world_camera = T_world_base * T_base_camera;
    for (RunSink* sink : sinks) sink->OnImage(image, T_world_camera);
    if (localizer != nullptr) TimedLocalizer(stats, [&] { localizer->OnImage(image); });
  }

  // Acts on the localizer's request once, when its id is new. NextRequest() is a cached answer (the localizer
  // decides once per update), so polling it every tick is cheap.
  void ApplyLocalizerRequest(RunStats& stats) {
    if (localizer == nullptr) return;
    const bool follow_tilt = scenario.pan_tilt.mode == PanTiltSpec::Mode::kLocalizer;
    if (!follow_tilt && !scenario.robot.camera.enabled) return;
    // A counted sweep that has ended hands over to the request's tilt.
    if (follow_tilt && hold_after_sweep && !pan_tilt.sweeping()) {
      pan_tilt.CommandTilt(*hold_after_sweep, acted_request_id);
      hold_after_sweep.reset();
    }
    // At most one picture per tick: a request that meets a periodic capture gets the next tick.
    if (image_request_id != 0 && last_image_tick != tick) {
      ++stats.requested_images;
      CaptureImage(stats, image_request_id);
      image_request_id = 0;
    }
    const SensingRequest req = localizer->NextRequest();
    if (req.id == 0 || req.id == acted_request_id) return;
    acted_request_id = req.id;
    if (req.capture_image) {
      if (!scenario.robot.camera.enabled) {
        ++stats.ignored_image_requests;
      } else if (last_image_tick != tick) {
        ++stats.requested_images;
        CaptureImage(stats, req.id);
      } else {
        image_request_id = req.id;
      }
    }
    if (!follow_tilt) return;
    hold_after_sweep.reset();
    if (req.sweep) {
      pan_tilt.CommandTiltSweep(req.sweep->from_rad, req.sweep->to_rad, req.sweep->rate_rps, req.sweep->passes,
                                req.id);
      hold_after_sweep = req.tilt_rad;
    } else if (req.tilt_rad) {
      pan_tilt.CommandTilt(*req.tilt_rad, req.id);
    }
  }

  // Samples every sensor due at the current tick.
  void Sense(RunStats& stats) {
    const double t = TickTime(tick);
    if (groundtruth_schedule.Due(tick)) EmitGroundTruth(t);
    if (odometry_schedule.Due(tick)) {
      std::array<double, 4> wheels{};
      for (int w = 0; w < PhysicsWorld::kNumWheels; ++w) wheels[w] = physics.wheel_angle_rad(w);
      ApplyWheelSlip(t, wheels);
      Odometry odo = odometry.Update(t, wheels);
      odo.T_odom_base = T_odom_jump * odo.T_odom_base;  // identity until an odometry_jump
      T_odom_base_latest = odo.T_odom_base;
      ++stats.odometry_samples;
      for (RunSink* sink : sinks) sink->OnOdometry(odo, T_world_odom);
      if (localizer != nullptr) TimedLocalizer(stats, [&] { localizer->OnOdometry(odo); });
    }
    if (imu_schedule.Due(tick)) {
      ImuTruth truth;
      truth.T_world_base = physics.T_world_base();
      truth.angular_velocity_world_rps = physics.angular_velocity_world_rps();
      truth.linear_acceleration_world_mps2 = physics.linear_acceleration_world_mps2();
      Imu sample = imu.Sample(t, truth, last_imu_s ? t - *last_imu_s : 0.0);
      for (const ScenarioEvent& e : scenario.events) {
        if (e.kind != ScenarioEvent::Kind::kImuBiasStep || !e.ActiveAt(t)) continue;
        sample.angular_velocity_rps += e.gyro_bias_rps;
        sample.linear_acceleration_mps2 += e.accel_bias_mps2;
      }
      last_imu_s = t;
      ++stats.imu_samples;
      for (RunSink* sink : sinks) sink->OnImu(sample);
      if (localizer != nullptr) TimedLocalizer(stats, [&] { localizer->OnImu(sample); });
    }
    if (laser_schedule.Due(tick)) {
      EmitGroundTruth(t);
      LaserPoseAtScan pose;
      pose.T_world_base = physics.T_world_base();
      pose.T_base_laser_true = pan_tilt.T_base_laser();
      pose.tilt_encoder_rad = pan_tilt.ReadTiltEncoder();
      pose.pan_encoder_rad = pan_tilt.ReadPanEncoder();
      pose.T_base_laser_measured = LaserPoseInBase(scenario.robot.pan_tilt, pose.tilt_encoder_rad, pose.pan_encoder_rad);
      pose.request_id = pan_tilt.request_id();
      pose.sweep_index = pan_tilt.sweep_index();
      const Clock::time_point t0 = Clock::now();
      // The walking people at the scan time, cast beside the static world.
      std::optional<DynamicShapes> people;
      if (!scenario.world.people.empty()) {
        std::vector<int> person_of_shape;
        const std::vector<Shape> shapes = PeopleShapesAt(scenario.world, t, &person_of_shape);
        people.emplace(shapes, person_of_shape);
      }
      LaserScan scan = laser.Scan(raycaster, t, pose, people ? &*people : nullptr);
      stats.laser_wall_s += Seconds(Clock::now() - t0);
      stats.rays = laser.rays_cast();
      // A silent outage delivers nothing (the laser's own noise stream still advanced, so the scans after the
      // window are those of a run without it).
      if (!ApplyLaserFaults(t, scan)) {
        ++stats.suppressed_scans;
      } else {
      ++stats.scans;
      const ScanTruth truth{pose.T_world_base, pose.T_base_laser_true};
      for (RunSink* sink : sinks) sink->OnLaserScan(scan, truth);
      if (localizer != nullptr) {
        TimedLocalizer(stats, [&] { localizer->OnLaserScan(scan); });
        last_estimate = localizer->Estimate();
        if (last_estimate.valid) {
          last_valid_estimate = last_estimate;
          T_odom_base_at_estimate = T_odom_base_latest;
        }
        for (RunSink* sink : sinks) sink->OnEstimate(last_estimate);
      }
      }
    }
    if (camera_schedule.Due(tick)) CaptureImage(stats);
    ApplyLocalizerRequest(stats);
  }

  // ---- timed faults (Scenario::events); each is a no-op outside its window ----
  // False when the scan is not delivered at all (a silent outage).
  bool ApplyLaserFaults(double t, LaserScan& scan) {
    for (const ScenarioEvent& e : scenario.events) {
      if (!e.ActiveAt(t)) continue;
      if (e.kind == ScenarioEvent::Kind::kLaserOutage) {
        if (e.laser_silent) return false;
        std::fill(scan.max_range.begin(), scan.max_range.end(), LaserScan::kBeamInvalid);
        std::fill(scan.ranges_m.begin(), scan.ranges_m.end(), static_cast<float>(scan.max_range_m));
      } else if (e.kind == ScenarioEvent::Kind::kLaserSpurious) {
        for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
          if (EventUniform() >= e.spurious_fraction) continue;
          const double lo = 0.05, hi = std::min(e.spurious_max_range_m, scan.max_range_m);
          scan.ranges_m[i] = static_cast<float>(lo + (hi - lo) * EventUniform());
          scan.max_range[i] = LaserScan::kBeamHit;
        }
      }
    }
    return true;
  }

  void ApplyCameraFaults(double t, Image& image) const {
    for (const ScenarioEvent& e : scenario.events) {
      if (!e.ActiveAt(t)) continue;
      if (e.kind == ScenarioEvent::Kind::kCameraBlackout) {
        std::fill(image.rgb.begin(), image.rgb.end(), uint8_t{0});
      } else if (e.kind == ScenarioEvent::Kind::kCameraOverexposure) {
        for (uint8_t& v : image.rgb) v = static_cast<uint8_t>(std::min(255.0, std::round(v * e.overexposure_gain)));
      }
    }
  }

  // The encoders over-report each wheel's rotation by the slip factor during a wheel_slip window; the extra
  // rotation they reported stays in their count afterwards (as on a real robot).
  void ApplyWheelSlip(double t, std::array<double, 4>& wheels) {
    for (int w = 0; w < PhysicsWorld::kNumWheels; ++w) {
      const double delta = last_true_wheel_rad ? wheels[w] - (*last_true_wheel_rad)[w] : 0.0;
      for (const ScenarioEvent& e : scenario.events) {
        if (e.kind == ScenarioEvent::Kind::kWheelSlip && e.ActiveAt(t)) wheel_slip_extra_rad[w] += e.wheel_slip * delta;
      }
    }
    last_true_wheel_rad = wheels;
    for (int w = 0; w < PhysicsWorld::kNumWheels; ++w) wheels[w] += wheel_slip_extra_rad[w];
  }

  // Portable uniform draw in [0, 1) from the events' own stream (drawn only while a fault needs it).
  double EventUniform() { return static_cast<double>(event_rng() >> 11) * (1.0 / 9007199254740992.0); }

  // The pose the controller steers on: truth, or what the robot knows (see RunnerParams).
  Eigen::Isometry3d ControllerPose() const {
    if (!follow_estimate) return physics.T_world_base();
    if (!last_valid_estimate) return T_world_odom * T_odom_base_latest;
    // Odometry increments are planar in the odometry frame; applied in the estimate's frame as the robot moved.
    return last_valid_estimate->T_world_base * (T_odom_base_at_estimate.inverse() * T_odom_base_latest);
  }

  template <typename F>
  void TimedLocalizer(RunStats& stats, F&& f) {
    const Clock::time_point t0 = Clock::now();
    f();
    stats.localizer_wall_s += Seconds(Clock::now() - t0);
  }

  const Scenario& scenario;
  Localizer* localizer;
  RunnerParams params;
  PhysicsWorld physics;
  WorldRaycaster raycaster;
  PanTiltUnit pan_tilt;
  LaserScanner laser;
  ImuSensor imu;
  WheelOdometry odometry;
  std::unique_ptr<Controller> controller;
  TickSchedule laser_schedule, imu_schedule, odometry_schedule, groundtruth_schedule;
  bool camera_wanted;
  TickSchedule camera_schedule;  // rate 0 unless the camera is wanted
  std::unique_ptr<WorldCamera> camera;  // created by the first capture
  int64_t last_image_tick = -1;
  bool follow_estimate;
  int64_t end_tick;
  int64_t tick = 0;
  int64_t last_groundtruth_tick = -1;
  std::size_t next_event = 0;  // into scenario.events
  bool started = false;
  bool scan_sweep_requested = false;
  std::optional<double> last_imu_s;
  std::mt19937_64 event_rng{DeriveSeed(scenario.seed, "events")};
  std::optional<std::array<double, 4>> last_true_wheel_rad;
  std::array<double, 4> wheel_slip_extra_rad{};
  Eigen::Isometry3d T_odom_jump = Eigen::Isometry3d::Identity();
  uint64_t acted_request_id = 0;      // the last localizer request acted on
  uint64_t image_request_id = 0;      // a requested image deferred to the next tick
  std::optional<double> hold_after_sweep;  // the tilt a counted sweep of the current request ends on
  PoseEstimate last_estimate;
  std::optional<PoseEstimate> last_valid_estimate;
  Eigen::Isometry3d T_odom_base_latest = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_odom_base_at_estimate = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_odom = Eigen::Isometry3d::Identity();
  std::vector<RunSink*> sinks;
};

ScenarioRunner::ScenarioRunner(const Scenario& scenario, Localizer* localizer, RunnerParams params) {
  const Clock::time_point t0 = Clock::now();
  impl_ = std::make_unique<Impl>(scenario, localizer, params);
  stats_.setup_wall_s = Seconds(Clock::now() - t0);
}

ScenarioRunner::~ScenarioRunner() = default;

void ScenarioRunner::AddSink(RunSink* sink) { impl_->sinks.push_back(sink); }

double ScenarioRunner::time_s() const { return impl_->TickTime(impl_->tick); }
const PhysicsWorld& ScenarioRunner::physics() const { return impl_->physics; }
const PanTiltUnit& ScenarioRunner::pan_tilt() const { return impl_->pan_tilt; }
const Eigen::Isometry3d& ScenarioRunner::T_world_odom() const { return impl_->T_world_odom; }

bool ScenarioRunner::Step() {
  if (finished_) return false;
  Impl& m = *impl_;
  const Clock::time_point wall0 = Clock::now();
  if (!m.started) {
    m.started = true;
    m.Sense(stats_);
  }
  const double dt = 1.0 / m.scenario.physics_hz;
  // Events due by this tick (a kidnap), after its samples and before the step; nobody is told.
  for (; m.next_event < m.scenario.events.size() &&
         std::llround(m.scenario.events[m.next_event].at_s * m.scenario.physics_hz) <= m.tick;
       ++m.next_event) {
    const ScenarioEvent& e = m.scenario.events[m.next_event];
    if (e.kind == ScenarioEvent::Kind::kTeleport) {
      const Eigen::Matrix3d R_world_base_before = m.physics.T_world_base().linear();
      m.physics.Teleport(e.T_world_base_teleport);
      if (e.teleport_ahrs_carried) m.imu.Carry(m.physics.T_world_base().linear() * R_world_base_before.transpose());
    }
    if (e.kind == ScenarioEvent::Kind::kOdometryJump) m.T_odom_jump = e.odometry_jump * m.T_odom_jump;
  }

  ControllerInput in;
  in.t_s = m.TickTime(m.tick);
  in.dt_s = dt;
  in.T_world_base = m.ControllerPose();
  in.speed_mps = m.physics.T_world_base().linear().col(0).dot(m.physics.linear_velocity_world_mps());
  in.scan_complete = m.scan_sweep_requested && !m.pan_tilt.sweeping();
  const ControllerOutput cmd = m.controller->Update(in);
  if (m.scenario.controller.kind == ControllerSpec::Kind::kStopScanGo) {
    if (cmd.scanning && !m.scan_sweep_requested) {
      m.pan_tilt.CommandTiltSweep(m.scenario.pan_tilt.sweep_from_rad, m.scenario.pan_tilt.sweep_to_rad,
                                  m.scenario.pan_tilt.rate_rps, 2);
      m.scan_sweep_requested = true;
    } else if (!cmd.scanning) {
      m.scan_sweep_requested = false;
    }
  }
  m.physics.SetVelocityCommand(cmd.v_mps, cmd.omega_rps);

  const Clock::time_point p0 = Clock::now();
  m.physics.Step();
  stats_.physics_wall_s += Seconds(Clock::now() - p0);
  m.pan_tilt.Step(dt);
  ++m.tick;
  ++stats_.steps;
  if (m.physics.in_contact_with_obstacle()) ++stats_.obstacle_contact_steps;
  if (m.physics.in_contact_with_person()) ++stats_.person_contact_steps;
  m.Sense(stats_);

  stats_.sim_time_s = m.TickTime(m.tick);
  stats_.route_progress_m = m.controller->route_progress_m();
  stats_.route_done = m.controller->done();
  stats_.wall_time_s += Seconds(Clock::now() - wall0);
  if (m.tick >= m.end_tick || stats_.route_done) finished_ = true;
  return !finished_;
}

const RunStats& ScenarioRunner::Run(const std::function<void(const RunStats&)>& progress) {
  const int64_t ticks_per_report = std::max<int64_t>(1, std::llround(impl_->scenario.physics_hz));
  while (Step()) {
    if (progress && impl_->tick % ticks_per_report == 0) progress(stats_);
  }
  if (progress) progress(stats_);
  return stats_;
}

}  // namespace simloc::sim
