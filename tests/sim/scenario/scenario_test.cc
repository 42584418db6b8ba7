// Tests for scenario parsing: every section into typed data, defaults, sensor overrides through the robot
// parser, the start pose, the reserved sections, and strict errors naming line and key.
#include "sim/scenario/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"

namespace simloc::sim {
namespace {

// Scenario text named as if it lived in tests/data/scenarios/, so `world: tiny_world.yaml` resolves there.
const std::string kName = std::string(SIMLOC_DATA_DIR) + "/tests/data/scenarios/inline.yaml";

Scenario Parse(const std::string& yaml) { return LoadScenarioFromString(yaml, kName); }

InputError ParseError(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected InputError for:\n" << yaml;
  return InputError("", 0, "", "");
}

const std::string kHeader = "world: tiny_world.yaml\nduration_s: 10\n";

TEST(ScenarioTest, ParsesEverySection) {
  const Scenario s = Parse(kHeader +
                           "name: full\n"
                           "seed: 42\n"
                           "physics_hz: 480\n"
                           "robot: pioneer2at\n"
                           "start: {x: 1.5, y: -2, yaw_deg: 90}\n"
                           "controller:\n"
                           "  waypoints: {points: [[0, 0], [5, 0], [5, 5]], speed_mps: 0.4, lookahead_m: 0.8}\n"
                           "pan_tilt: {mode: sweep, sweep_from_deg: 10, sweep_to_deg: -30, rate_deg_s: 20}\n"
                           "outputs: {points_ply: false, scans: true, scans_csv: true}\n");
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.duration_s, 10.0);
  EXPECT_EQ(s.physics_hz, 480.0);
  EXPECT_EQ(s.world.name, "tiny_world");
  EXPECT_EQ(s.robot.name, "pioneer2at");
  EXPECT_TRUE(s.T_world_base_start.translation().isApprox(Eigen::Vector3d(1.5, -2, 0)));
  EXPECT_NEAR(RpyFromRotation(s.T_world_base_start.linear()).yaw_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(s.controller.kind, ControllerSpec::Kind::kWaypoints);
  ASSERT_EQ(s.controller.route.points_m.size(), 3u);
  EXPECT_EQ(s.controller.route.points_m[2], Eigen::Vector2d(5, 5));
  EXPECT_EQ(s.controller.route.speed_mps, 0.4);
  EXPECT_EQ(s.controller.route.lookahead_m, 0.8);
  EXPECT_FALSE(s.controller.route.loop);
  EXPECT_EQ(s.pan_tilt.mode, PanTiltSpec::Mode::kSweep);
  EXPECT_NEAR(s.pan_tilt.sweep_from_rad, DegToRad(10), 1e-12);
  EXPECT_NEAR(s.pan_tilt.sweep_to_rad, DegToRad(-30), 1e-12);
  EXPECT_NEAR(s.pan_tilt.rate_rps, DegToRad(20), 1e-12);
  EXPECT_FALSE(s.outputs.points_ply);
  EXPECT_TRUE(s.outputs.scans_csv);
  EXPECT_FALSE(s.localizer_section.has_value());
}

TEST(ScenarioTest, DefaultsAndPathStart) {
  const Scenario s = Parse(kHeader + "controller:\n  waypoints: {path: square}\n");
  EXPECT_EQ(s.name, "inline");
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.physics_hz, 240.0);
  EXPECT_EQ(s.robot.name, "pioneer2at");
  EXPECT_EQ(s.controller.route.path_name, "square");
  EXPECT_TRUE(s.controller.route.loop);  // the world path is closed
  EXPECT_EQ(s.controller.route.laps, 1);
  EXPECT_EQ(s.pan_tilt.mode, PanTiltSpec::Mode::kFixed);
  // Without a start the robot starts on the route's first point, facing the second: (0, 0) towards (6, 0).
  EXPECT_TRUE(s.T_world_base_start.translation().isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_NEAR(RpyFromRotation(s.T_world_base_start.linear()).yaw_rad, 0.0, 1e-12);
  const Scenario t = Parse(kHeader + "start: {at_path_start: true, z: 0.5}\ncontroller:\n"
                                     "  waypoints: {points: [[1, 1], [1, 3]]}\n");
  EXPECT_TRUE(t.T_world_base_start.translation().isApprox(Eigen::Vector3d(1, 1, 0.5)));
  EXPECT_NEAR(RpyFromRotation(t.T_world_base_start.linear()).yaw_rad, std::numbers::pi / 2, 1e-12);
}

TEST(ScenarioTest, LightingOverridesTheWorldsOwn) {
  const std::string route = "controller:\n  waypoints: {path: square}\n";
  const Scenario plain = Parse(kHeader + route);
  const Scenario dim = Parse(kHeader + route + "lighting: {ambient: [0.05, 0.05, 0.06], sun_direction: [1, 0, -0.2]}\n");
  EXPECT_TRUE(dim.world.lighting.ambient.isApprox(Eigen::Vector3d(0.05, 0.05, 0.06)));
  EXPECT_NEAR(dim.world.lighting.sun_direction.norm(), 1.0, 1e-12);
  EXPECT_TRUE(dim.world.lighting.sun_color.isApprox(plain.world.lighting.sun_color));  // untouched keys stay
  const InputError e = ParseError(kHeader + route + "lighting: {ambiant: [0.1, 0.1, 0.1]}\n");
  EXPECT_EQ(e.key(), "lighting.ambiant");
  EXPECT_GT(e.line(), 0);
}

TEST(ScenarioTest, VelocityScriptAndStopScanGo) {
  const Scenario v = Parse(kHeader + "controller:\n  velocity_script:\n"
                                     "    - {duration_s: 2, v_mps: 0.3}\n    - {duration_s: 1, omega_deg_s: -45}\n");
  ASSERT_EQ(v.controller.script.size(), 2u);
  EXPECT_EQ(v.controller.script[0].v_mps, 0.3);
  EXPECT_NEAR(v.controller.script[1].omega_rps, -std::numbers::pi / 4, 1e-12);
  const Scenario g = Parse(kHeader + "controller:\n  stop_scan_go: {path: square, every_m: 3, loop: true, laps: 2}\n"
                                     "pan_tilt: {mode: sweep}\n");
  EXPECT_EQ(g.controller.kind, ControllerSpec::Kind::kStopScanGo);
  EXPECT_EQ(g.controller.every_m, 3.0);
  EXPECT_EQ(g.controller.route.laps, 2);
}

TEST(ScenarioTest, SensorOverridesGoThroughTheRobotParser) {
  const Scenario s = Parse(kHeader + "controller:\n  waypoints: {path: square}\n"
                                     "sensors:\n  laser: {range_noise_m: 0.05, dropout_probability: 0.02}\n"
                                     "  imu: {gyro_noise_density_rad_s_sqrt_hz: 0.01}\n");
  EXPECT_EQ(s.robot.laser.range_noise_m, 0.05);
  EXPECT_EQ(s.robot.laser.dropout_probability, 0.02);
  EXPECT_EQ(s.robot.imu.gyro_noise_density_rps_sqrt_hz, 0.01);
  EXPECT_EQ(s.robot.laser.beams, 181);  // untouched keys keep the robot file's values
  const InputError body = ParseError(kHeader + "controller:\n  waypoints: {path: square}\n"
                                               "sensors:\n  body: {mass_kg: 3}\n");
  EXPECT_EQ(body.key(), "sensors.body");
  EXPECT_EQ(body.line(), 6);
  const InputError unknown = ParseError(kHeader + "controller:\n  waypoints: {path: square}\n"
                                                  "sensors:\n  laser: {beams: 91, warp: 1}\n");
  EXPECT_EQ(unknown.key(), "sensors.laser.warp");
}

TEST(ScenarioTest, ReservedSectionsAreKeptRaw) {
  const Scenario s = Parse(kHeader + "controller:\n  waypoints: {path: square}\n"
                                     "localizer:\n  particles: 1000\n  whatever: [1, 2]\n"
                                     "expect:\n  position_error_mean_m: {max: 0.3}\n");
  ASSERT_TRUE(s.localizer_section.has_value());
  ASSERT_TRUE(s.expect_section.has_value());
  EXPECT_EQ(s.localizer_section->Get<int>("particles"), 1000);
  EXPECT_EQ(s.localizer_section->line(), 6);
  EXPECT_TRUE(s.expect_section->Has("position_error_mean_m"));
}

TEST(ScenarioTest, EventsTeleportTheRobotOnTheTerrain) {
  const Scenario s = Parse(kHeader +
                           "controller:\n  waypoints: {path: square}\n"
                           "events:\n"
                           "  - {at_s: 2.5, teleport: {x: 4, y: -3, yaw_deg: 180}}\n"
                           "  - {at_s: 7, teleport: {x: -1, y: 2, z: 0.5, ahrs: carried}}\n");
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_FALSE(s.events[0].teleport_ahrs_carried);  // default: the AHRS is not told (stale)
  EXPECT_TRUE(s.events[1].teleport_ahrs_carried);
  EXPECT_EQ(s.events[0].kind, ScenarioEvent::Kind::kTeleport);
  EXPECT_EQ(s.events[0].at_s, 2.5);
  // z from the terrain (flat at 0) unless given; yaw in degrees; no roll or pitch.
  EXPECT_TRUE(s.events[0].T_world_base_teleport.translation().isApprox(Eigen::Vector3d(4, -3, 0)));
  EXPECT_NEAR(std::abs(RpyFromRotation(s.events[0].T_world_base_teleport.linear()).yaw_rad), std::numbers::pi, 1e-12);
  EXPECT_EQ(s.events[1].at_s, 7.0);
  EXPECT_TRUE(s.events[1].T_world_base_teleport.translation().isApprox(Eigen::Vector3d(-1, 2, 0.5)));
  EXPECT_TRUE(s.events[1].T_world_base_teleport.linear().isIdentity(1e-12));
  EXPECT_TRUE(Parse(kHeader + "controller:\n  waypoints: {path: square}\n").events.empty());
}

TEST(ScenarioTest, BadEventsNameLineAndKey) {
  const std::string head = kHeader + "controller:\n  waypoints: {path: square}\nevents:\n";  // events on line 5
  struct Case {
    std::string events;
    std::string key;
    int line;
    std::string reason;
  };
  const std::vector<Case> cases = {
      {"  - {at_s: 10, teleport: {x: 1, y: 1}}\n", "events[0].at_s", 6, "before the end of the run"},
      {"  - {at_s: 12.5, teleport: {x: 1, y: 1}}\n", "events[0].at_s", 6, "duration_s"},
      {"  - {at_s: -1, teleport: {x: 1, y: 1}}\n", "events[0].at_s", 6, "negative"},
      {"  - {at_s: 3, teleport: {x: 1, y: 1}}\n  - {at_s: 2, teleport: {x: 1, y: 1}}\n", "events[1].at_s", 7,
       "increasing time order"},
      {"  - {at_s: 3, teleport: {x: 25, y: 1}}\n", "events[0].teleport.x", 6, "off the map"},
      {"  - {at_s: 3, teleport: {x: 1, y: -30}}\n", "events[0].teleport.y", 6, "off the map"},
      {"  - {at_s: 3, teleport: {x: 1, y: 1, roll_deg: 5}}\n", "events[0].teleport.roll_deg", 6, ""},
      {"  - {at_s: 3, teleport: {x: 1}}\n", "events[0].teleport.y", 6, ""},
      {"  - {at_s: 3, teleport: {x: 1, y: 1, ahrs: told}}\n", "events[0].teleport.ahrs", 6, ""},
      {"  - {at_s: 3}\n", "events[0].teleport", 6, ""},
      {"  - {at_s: 3, teleport: {x: 1, y: 1}, warp: 2}\n", "events[0].warp", 6, ""},
      {"  {at_s: 3}\n", "events", 6, "list of events"},
  };
  for (const Case& c : cases) {
    const InputError e = ParseError(head + c.events);
    EXPECT_EQ(e.key(), c.key) << e.what() << "\n" << c.events;
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.file(), kName) << e.what();
    EXPECT_NE(std::string(e.reason()).find(c.reason), std::string::npos) << e.what();
  }
}

TEST(ScenarioTest, StrictErrorsNameLineAndKey) {
  struct Case {
    std::string yaml;
    std::string key;
    int line;
  };
  const std::string ctl = "controller:\n  waypoints: {path: square}\n";  // lines 3-4
  const std::vector<Case> cases = {
      {kHeader + ctl + "colour: red\n", "colour", 5},
      {"world: tiny_world.yaml\nduration_s: 0\n" + ctl, "duration_s", 2},
      {"world: tiny_world.yaml\n" + ctl, "duration_s", 0},
      {"world: tiny_world.yaml\nduration_s: 1e300\n" + ctl, "duration_s", 2},
      {kHeader + ctl + "physics_hz: 100\n", "physics_hz", 5},
      {kHeader + ctl + "seed: -3\n", "seed", 5},
      {kHeader + "controller:\n  waypoints: {path: square, laps: 2, loop: false}\n", "controller.waypoints.laps", 4},
      {kHeader + "controller:\n  waypoints: {path: square}\n  velocity_script: []\n", "controller", 4},
      {kHeader + "controller:\n  fly: {}\n", "controller.fly", 4},
      {kHeader + "controller:\n  stop_scan_go: {path: square}\n", "controller.stop_scan_go.every_m", 4},
      {kHeader + "controller:\n  stop_scan_go: {path: square, every_m: 2}\n", "pan_tilt", 0},
      {kHeader + "controller:\n  velocity_script:\n    - {duration_s: 1, speed: 2}\n",
       "controller.velocity_script[0].speed", 5},
      {kHeader + ctl + "start: {x: 1}\n", "start.y", 5},
      {kHeader + ctl + "start: {at_path_start: true, x: 1}\n", "start.x", 5},
      {kHeader + ctl + "pan_tilt: {mode: sweep, sweep_from_deg: 5, sweep_to_deg: 5}\n", "pan_tilt.sweep_to_deg", 5},
      {kHeader + ctl + "pan_tilt: {tilt_deg: 120}\n", "pan_tilt.tilt_deg", 5},
      {kHeader + ctl + "outputs: {video: true}\n", "outputs.video", 5},
      {"world: nowhere/tiny.yaml\nduration_s: 1\n" + ctl, "world", 1},
      {kHeader + "robot: robby\n" + ctl, "robot", 3},
  };
  for (const Case& c : cases) {
    try {
      Parse(c.yaml);
      ADD_FAILURE() << "no error for:\n" << c.yaml;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what() << "\n" << c.yaml;
      if (c.line > 0) {
        EXPECT_EQ(e.line(), c.line) << e.what();
      }
      EXPECT_EQ(e.file(), kName) << e.what();
    }
  }
}

}  // namespace
}  // namespace simloc::sim
