// Strict parsing of scenario files, including the world and robot they name.
#include "sim/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "localizer/common/pose.h"
#include "sim/common/data_paths.h"
#include "sim/robot/robot_loader.h"
#include "sim/world/world_loader.h"

namespace simloc::sim {
namespace {

// Positions within 100 km of the origin and heights within 10 km (docs/formats.md, "Value ranges").
constexpr double kMaxCoordinateM = 1e5;
constexpr double kMaxHeightM = 1e4;

std::vector<Eigen::Vector2d> ParsePoints(const YamlReader& list) {
  std::vector<Eigen::Vector2d> pts;
  for (const YamlReader& item : list.Items()) {
    const std::vector<YamlReader> xy = item.IsSequence() ? item.Items() : std::vector<YamlReader>{};
    if (xy.size() != 2) item.FailHere("expected a point [x, y] in metres");
    pts.emplace_back(xy[0].As<double>(), xy[1].As<double>());
    if (!(pts.back().cwiseAbs().maxCoeff() <= kMaxCoordinateM)) item.FailHere("each coordinate must be in [-100000, 100000] m");
  }
  return pts;
}

// The route of a waypoints or stop_scan_go controller: literal points or a named world path.
RouteSpec ParseRoute(const YamlReader& r, const WorldDescription& world) {
  RouteSpec route;
  const bool has_points = r.Has("points");
  const bool has_path = r.Has("path");
  if (has_points == has_path) r.FailHere("give exactly one of `points` or `path`");
  bool default_loop = false;
  if (has_points) {
    route.points_m = ParsePoints(r.Child("points"));
  } else {
    route.path_name = r.Get<std::string>("path");
    const WorldPath* path = world.FindPath(route.path_name);
    if (path == nullptr) {
      std::string names;
      for (const WorldPath& p : world.paths) names += (names.empty() ? "" : ", ") + p.name;
      r.Fail("path", "world '" + world.name + "' has no path '" + route.path_name + "'" +
                         (names.empty() ? std::string(" (it has no paths)") : " (paths: " + names + ")"));
    }
    route.points_m = path->points_m;
    default_loop = path->closed;
  }
  if (route.points_m.size() < 2) r.Fail(has_points ? "points" : "path", "a route needs at least 2 points");
  route.speed_mps = r.GetInRange("speed_mps", 0.01, 50.0, route.speed_mps);
  route.loop = r.Get<bool>("loop", default_loop);
  const int laps = r.Get<int>("laps", 1);
  if (laps < 0 || laps > 1'000'000) r.Fail("laps", "must be in [0, 1000000] (0 = loop until duration_s)");
  if (r.Has("laps") && !route.loop) r.Fail("laps", "only a looping route (loop: true) has laps");
  route.laps = laps;
  route.lookahead_m = r.GetInRange("lookahead_m", 0.01, 1000.0, route.lookahead_m);
  route.goal_tolerance_m = r.GetInRange("goal_tolerance_m", 0.01, 1000.0, route.goal_tolerance_m);
  return route;
}

ControllerSpec ParseController(const YamlReader& c, const WorldDescription& world) {
  ControllerSpec spec;
  if (!c.IsMap()) c.FailHere("expected one of: waypoints, velocity_script, stop_scan_go");
  std::vector<std::string> keys = c.Keys();
  std::erase(keys, std::string("follow"));
  if (keys.size() != 1) c.FailHere("give exactly one controller: waypoints, velocity_script or stop_scan_go");
  const std::string& kind = keys.front();
  spec.follow_estimate = c.GetEnum("follow", {"ground_truth", "estimate"}, "ground_truth") == "estimate";
  if (spec.follow_estimate && kind == "velocity_script") {
    c.Fail("follow", "a velocity_script does not steer on a pose (follow: estimate needs waypoints or stop_scan_go)");
  }
  if (kind == "waypoints" || kind == "stop_scan_go") {
    const YamlReader r = c.Child(kind);
    spec.kind = kind == "waypoints" ? ControllerSpec::Kind::kWaypoints : ControllerSpec::Kind::kStopScanGo;
    spec.route = ParseRoute(r, world);
    if (spec.kind == ControllerSpec::Kind::kStopScanGo) spec.every_m = r.GetInRange("every_m", 0.01, 1e4);
    r.Finish();
  } else if (kind == "velocity_script") {
    const YamlReader list = c.Child(kind);
    spec.kind = ControllerSpec::Kind::kVelocityScript;
    for (const YamlReader& item : list.Items()) {
      VelocitySegment seg;
      seg.duration_s = item.GetInRange("duration_s", 1e-3, kMaxScenarioDurationS);
      seg.v_mps = item.GetInRange("v_mps", -50.0, 50.0, 0.0);
      seg.omega_rps = DegToRad(item.GetInRange("omega_deg_s", -3600.0, 3600.0, 0.0));
      item.Finish();
      spec.script.push_back(seg);
    }
    if (spec.script.empty()) c.Fail(kind, "the script needs at least one segment");
  } else {
    c.Fail(kind, "unknown controller '" + kind + "' (expected one of: waypoints, velocity_script, stop_scan_go)");
  }
  c.Finish();
  return spec;
}

PanTiltSpec ParsePanTilt(const YamlReader& r) {
  PanTiltSpec spec;
  const std::string mode = r.GetEnum("mode", {"fixed", "sweep", "localizer"}, "fixed");
  spec.mode = mode == "fixed" ? PanTiltSpec::Mode::kFixed
              : mode == "sweep" ? PanTiltSpec::Mode::kSweep
                                : PanTiltSpec::Mode::kLocalizer;
  spec.tilt_rad = DegToRad(r.GetInRange("tilt_deg", -90.0, 90.0, RadToDeg(spec.tilt_rad)));
  spec.sweep_from_rad = DegToRad(r.GetInRange("sweep_from_deg", -90.0, 90.0, RadToDeg(spec.sweep_from_rad)));
  spec.sweep_to_rad = DegToRad(r.GetInRange("sweep_to_deg", -90.0, 90.0, RadToDeg(spec.sweep_to_rad)));
  spec.rate_rps = DegToRad(r.GetInRange("rate_deg_s", 0.01, 3600.0, RadToDeg(spec.rate_rps)));
  if (spec.mode == PanTiltSpec::Mode::kSweep && spec.sweep_from_rad == spec.sweep_to_rad) {
    r.Fail("sweep_to_deg", "a sweep needs two different angles");
  }
  r.Finish();
  return spec;
}

const std::vector<std::string> kEventKinds = {"teleport",        "odometry_jump",       "laser_outage",
                                              "laser_spurious",  "camera_blackout",     "camera_overexposure",
                                              "imu_bias_step",   "wheel_slip"};

Eigen::Vector3d GetVector3InRange(const YamlReader& r, std::string_view key, double limit) {
  const std::optional<Eigen::VectorXd> v = r.OptionalVector(key, 3);
  if (!v) return Eigen::Vector3d::Zero();
  if (!(v->cwiseAbs().maxCoeff() <= limit)) {
    char msg[64];
    std::snprintf(msg, sizeof(msg), "each component must be in [-%g, %g]", limit, limit);
    r.Fail(key, msg);
  }
  return *v;
}

// `events: [{at_s: S, duration_s: D, KIND: {...}}, ...]` with KIND one of kEventKinds: in non-decreasing time
// order, each before the end of the run; faults need duration_s, instant events must not have one; each
// teleport target on the world's terrain grid.
std::vector<ScenarioEvent> ParseEvents(const YamlReader& list, const Scenario& s) {
  if (!list.IsSequence()) list.FailHere("expected a list of events ({at_s: S, teleport: {x: X, y: Y, yaw_deg: D}})");
  std::vector<ScenarioEvent> events;
  for (const YamlReader& item : list.Items()) {
    if (!item.IsMap()) item.FailHere("expected an event {at_s: S, teleport: {...}}");
    ScenarioEvent e;
    e.at_s = item.Get<double>("at_s");
    if (!(e.at_s >= 0.0)) item.Fail("at_s", "must not be negative");
    if (!(e.at_s < s.duration_s))
      item.Fail("at_s", "the event at " + std::to_string(e.at_s) + " s is not before the end of the run (duration_s " +
                            std::to_string(s.duration_s) + " s)");
    if (!events.empty() && !(e.at_s >= events.back().at_s))
      item.Fail("at_s", "events must be in increasing time order (the one before is at " +
                            std::to_string(events.back().at_s) + " s)");
    std::string kind;
    for (const std::string& k : kEventKinds) {
      if (!item.Has(k)) continue;
      if (!kind.empty()) item.Fail(k, "one event, one kind: '" + kind + "' is given already (make two events)");
      kind = k;
    }
    if (kind.empty()) {
      std::string names;
      for (const std::string& k : kEventKinds) names += (names.empty() ? "" : ", ") + k;
      item.Fail("teleport", "an event needs one of: " + names);
    }
    e.kind = static_cast<ScenarioEvent::Kind>(std::find(kEventKinds.begin(), kEventKinds.end(), kind) - kEventKinds.begin());
    const bool instant = e.kind == ScenarioEvent::Kind::kTeleport || e.kind == ScenarioEvent::Kind::kOdometryJump;
    if (instant) {
      if (item.Has("duration_s")) item.Fail("duration_s", "a " + kind + " is instant: no duration_s");
    } else {
      e.duration_s = item.GetInRange("duration_s", 1e-3, kMaxScenarioDurationS);
    }
    const YamlReader t = item.Child(kind);
    if (!t.IsMap()) t.FailHere("expected a mapping (use {} for no settings)");
    switch (e.kind) {
      case ScenarioEvent::Kind::kTeleport: {
        const double x = t.Get<double>("x"), y = t.Get<double>("y");
        const Heightfield& hf = s.world.terrain;
        if (!(x >= hf.origin_x_m && x <= hf.max_x_m()))
          t.Fail("x", "off the map: world '" + s.world.name + "' spans x in [" + std::to_string(hf.origin_x_m) + ", " +
                          std::to_string(hf.max_x_m()) + "] m");
        if (!(y >= hf.origin_y_m && y <= hf.max_y_m()))
          t.Fail("y", "off the map: world '" + s.world.name + "' spans y in [" + std::to_string(hf.origin_y_m) + ", " +
                          std::to_string(hf.max_y_m()) + "] m");
        const double yaw = DegToRad(t.GetInRange("yaw_deg", -360.0, 360.0, 0.0));
        const std::optional<double> z =
            t.Has("z") ? std::optional<double>(t.GetInRange("z", -kMaxHeightM, kMaxHeightM)) : t.Optional<double>("z");
        e.T_world_base_teleport = MakePose(x, y, z ? *z : hf.HeightAt(x, y), 0.0, 0.0, yaw);
        e.teleport_ahrs_carried = t.GetEnum("ahrs", {"stale", "carried"}, "stale") == "carried";
        break;
      }
      case ScenarioEvent::Kind::kOdometryJump:
        e.odometry_jump = MakePose(t.GetInRange("x_m", -1000.0, 1000.0, 0.0), t.GetInRange("y_m", -1000.0, 1000.0, 0.0),
                                   0.0, 0.0, 0.0, DegToRad(t.GetInRange("yaw_deg", -360.0, 360.0, 0.0)));
        break;
      case ScenarioEvent::Kind::kLaserOutage:
        e.laser_silent = t.GetEnum("mode", {"dropouts", "silent"}, "dropouts") == "silent";
        break;
      case ScenarioEvent::Kind::kLaserSpurious:
        e.spurious_fraction = t.GetInRange("fraction", 0.0, 1.0, e.spurious_fraction);
        e.spurious_max_range_m = t.GetInRange("max_range_m", 0.1, 1000.0, e.spurious_max_range_m);
        break;
      case ScenarioEvent::Kind::kCameraBlackout: break;
      case ScenarioEvent::Kind::kCameraOverexposure:
        e.overexposure_gain = t.GetInRange("gain", 1.0, 1000.0, e.overexposure_gain);
        break;
      case ScenarioEvent::Kind::kImuBiasStep:
        e.gyro_bias_rps = GetVector3InRange(t, "gyro_rad_s", 1.0);
        e.accel_bias_mps2 = GetVector3InRange(t, "accel_mps2", 10.0);
        break;
      case ScenarioEvent::Kind::kWheelSlip:
        e.wheel_slip = t.GetInRange("slip", -0.9, 10.0, e.wheel_slip);
        break;
    }
    t.Finish();
    item.Finish();
    events.push_back(e);
  }
  return events;
}

std::filesystem::path ResolveExisting(const YamlReader& r, const std::string& key, const std::string& value,
                                      const std::string& kind) {
  const std::filesystem::path file = ResolveDataFile(value, kind, r.Directory());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    const bool is_path = value.find('/') != std::string::npos || value.ends_with(".yaml");
    r.Fail(key, is_path ? "file not found: " + file.string()
                        : "unknown " + kind.substr(0, kind.size() - 1) + " '" + value + "' (no " + file.string() + ")");
  }
  return file;
}

void CheckRate(const YamlReader& r, const char* what, double rate_hz, double physics_hz) {
  if (rate_hz > physics_hz) {
    r.Fail("physics_hz", std::string(what) + " rate " + std::to_string(rate_hz) + " Hz exceeds physics_hz " +
                             std::to_string(physics_hz));
  }
}

Scenario ParseScenario(const YamlReader& r) {
  Scenario s;
  s.source = r.file();
  s.name = r.Get<std::string>("name", std::filesystem::path(r.file()).stem().string());
  s.seed = r.Get<uint64_t>("seed", 0);
  s.duration_s = r.GetPositive("duration_s");
  if (s.duration_s > kMaxScenarioDurationS) r.Fail("duration_s", "must be at most 1e6 s (about 11 days)");
  s.physics_hz = r.Get<double>("physics_hz", 240.0);
  if (!(s.physics_hz >= 240.0 && s.physics_hz <= 5000.0)) r.Fail("physics_hz", "must be in [240, 5000] Hz");

  s.world_file = ResolveExisting(r, "world", r.Get<std::string>("world"), "worlds");
  s.world = LoadWorld(s.world_file);
  s.robot_file = ResolveExisting(r, "robot", r.Get<std::string>("robot", "pioneer2at"), "robots");
  s.robot = LoadRobot(s.robot_file);

  if (std::optional<YamlReader> sensors = r.OptionalChild("sensors")) {
    static const std::vector<std::string> kAllowed = {"laser", "imu", "odometry", "pan_tilt", "camera"};
    for (const std::string& key : sensors->Keys()) {
      if (std::find(kAllowed.begin(), kAllowed.end(), key) == kAllowed.end()) {
        sensors->Fail(key, "unknown sensor section (expected one of: laser, imu, odometry, pan_tilt, camera)");
      }
    }
    ApplyRobotOverrides(s.robot, *sensors);
    sensors->Finish();
  }
  CheckRate(r, "laser", s.robot.laser.rate_hz, s.physics_hz);
  CheckRate(r, "imu", s.robot.imu.rate_hz, s.physics_hz);
  CheckRate(r, "odometry", s.robot.odometry.rate_hz, s.physics_hz);

  s.controller = ParseController(r.Child("controller"), s.world);
  const bool has_route = s.controller.kind != ControllerSpec::Kind::kVelocityScript;

  // Start pose: explicit, or the first route point facing the second.
  double x = 0, y = 0, yaw = 0;
  std::optional<double> z;
  std::optional<YamlReader> start = r.OptionalChild("start");
  const bool at_path_start = start ? start->Get<bool>("at_path_start", false) : has_route;
  if (at_path_start) {
    if (!has_route) start->Fail("at_path_start", "needs a route (waypoints or stop_scan_go controller)");
    for (const char* key : {"x", "y", "yaw_deg"}) {
      if (start && start->Has(key)) start->Fail(key, "not allowed together with at_path_start: true");
    }
    const auto& pts = s.controller.route.points_m;
    x = pts[0].x();
    y = pts[0].y();
    yaw = std::atan2(pts[1].y() - pts[0].y(), pts[1].x() - pts[0].x());
  } else if (start) {
    x = start->GetInRange("x", -kMaxCoordinateM, kMaxCoordinateM);
    y = start->GetInRange("y", -kMaxCoordinateM, kMaxCoordinateM);
    yaw = DegToRad(start->GetInRange("yaw_deg", -360.0, 360.0, 0.0));
  }
  if (start) {
    z = start->Has("z") ? std::optional<double>(start->GetInRange("z", -kMaxHeightM, kMaxHeightM))
                        : start->Optional<double>("z");
    start->Finish();
  }
  const double z_m = z ? *z : s.world.terrain.HeightAt(x, y);
  s.T_world_base_start = MakePose(x, y, z_m, 0.0, 0.0, yaw);

  // The same place in other light (the coarse-to-fine paper's "bad illumination"): over the world's own.
  if (std::optional<YamlReader> light = r.OptionalChild("lighting")) ApplyLighting(s.world.lighting, *light);
  if (std::optional<YamlReader> pt = r.OptionalChild("pan_tilt")) s.pan_tilt = ParsePanTilt(*pt);
  if (s.controller.kind == ControllerSpec::Kind::kStopScanGo && s.pan_tilt.mode != PanTiltSpec::Mode::kSweep) {
    r.Fail("pan_tilt", "stop_scan_go needs pan_tilt mode: sweep (the sweep done at each stop)");
  }
  if (std::optional<YamlReader> out = r.OptionalChild("outputs")) {
    s.outputs.points_ply = out->Get<bool>("points_ply", s.outputs.points_ply);
    s.outputs.scans = out->Get<bool>("scans", s.outputs.scans);
    s.outputs.scans_csv = out->Get<bool>("scans_csv", s.outputs.scans_csv);
    out->Finish();
  }
  if (std::optional<YamlReader> events = r.OptionalChild("events")) s.events = ParseEvents(*events, s);
  s.localizer_section = r.OptionalChild("localizer");
  if (s.controller.follow_estimate && !s.localizer_section) {
    r.Child("controller").Fail("follow", "follow: estimate needs a `localizer:` section (there is no estimate)");
  }
  if (s.robot.camera.enabled) CheckRate(r, "camera", s.robot.camera.rate_hz, s.physics_hz);
  s.expect_section = r.OptionalChild("expect");
  r.Finish();
  return s;
}

}  // namespace

const char* ScenarioEventKindName(ScenarioEvent::Kind kind) {
  return kEventKinds[static_cast<std::size_t>(kind)].c_str();
}

const char* PanTiltModeName(PanTiltSpec::Mode mode) {
  switch (mode) {
    case PanTiltSpec::Mode::kFixed: return "fixed";
    case PanTiltSpec::Mode::kSweep: return "sweep";
    case PanTiltSpec::Mode::kLocalizer: return "localizer";
  }
  return "?";
}

Scenario LoadScenario(const std::filesystem::path& path) { return ParseScenario(YamlReader::LoadFile(path)); }

Scenario LoadScenario(const std::filesystem::path& path, const std::vector<YamlOverride>& overrides) {
  return ParseScenario(LoadYamlFileWithOverrides(path, overrides));
}

Scenario LoadScenarioFromString(const std::string& yaml, const std::string& name) {
  return ParseScenario(YamlReader::LoadString(yaml, name));
}

}  // namespace simloc::sim
