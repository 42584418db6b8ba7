// Walking people (sim/world/walking_people.h): where a person is at a time, its body, the `people:` section of
// world files, and the laser's view of a person through DynamicShapes beside the static ray caster.
#include "sim/world/walking_people.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "localizer/common/input_error.h"
#include "sim/world/world_loader.h"
#include "sim/world/world_raycaster.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

constexpr double kTolM = 1e-9;
constexpr double kPi = 3.14159265358979323846;

const char* kWorld = R"(
name: walkers
materials:
  - {name: clothes, color: [0.2, 0.2, 0.3]}
  - {name: skin, color: [0.7, 0.5, 0.4]}
terrain:
  flat: {size: [40, 40], cell_m: 1.0, height_m: 0.5}
paths:
  - {name: square, points: [[0, 0], [6, 0], [6, 6], [0, 6]], closed: true, width_m: 2.0}
people:
  - {name: crosser, waypoints: [[0, 0], [10, 0]], speed_mps: 1.0, material: clothes, skin_material: skin}
  - {name: looper, path: square, speed_mps: 2.0, start_offset_m: 3, material: clothes}
  - {name: backwards, path: square, speed_mps: -1.0, material: clothes}
  - {name: standing, waypoints: [[-5, -5], [-5, 5]], speed_mps: 0, start_offset_m: 2.5, material: clothes}
)";

double Yaw(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

TEST(WalkingPeopleTest, PingPongAlongAnOpenRoute) {
  const WorldDescription w = LoadWorldFromString(kWorld, "walkers.yaml");
  ASSERT_EQ(w.people.size(), 4u);
  const WalkingPerson& p = w.people[0];
  EXPECT_EQ(p.mode, WalkingPerson::Mode::kPingPong);  // the default for an open route
  EXPECT_NEAR(RouteLengthM(p), 10.0, kTolM);
  // Out along +x for 10 s, back along -x for the next 10 s, feet on the terrain (z 0.5).
  const PersonState at3 = PersonStateAt(p, w.terrain, 3.0);
  EXPECT_TRUE(at3.T_world_person.translation().isApprox(Eigen::Vector3d(3, 0, 0.5), kTolM));
  EXPECT_NEAR(Yaw(at3.T_world_person), 0.0, kTolM);
  const PersonState at13 = PersonStateAt(p, w.terrain, 13.0);
  EXPECT_TRUE(at13.T_world_person.translation().isApprox(Eigen::Vector3d(7, 0, 0.5), kTolM));
  EXPECT_NEAR(std::abs(Yaw(at13.T_world_person)), kPi, kTolM);
  const PersonState at21 = PersonStateAt(p, w.terrain, 21.0);
  EXPECT_TRUE(at21.T_world_person.translation().isApprox(Eigen::Vector3d(1, 0, 0.5), kTolM));
  // The legs swing with the distance walked: a half cycle per stride.
  EXPECT_NEAR(at3.gait_phase_rad, kPi * 3.0 / p.stride_m, kTolM);
}

TEST(WalkingPeopleTest, LoopsAClosedPathEitherWay) {
  const WorldDescription w = LoadWorldFromString(kWorld, "walkers.yaml");
  const WalkingPerson& looper = w.people[1];
  EXPECT_EQ(looper.mode, WalkingPerson::Mode::kLoop);
  EXPECT_NEAR(RouteLengthM(looper), 24.0, kTolM);
  // 3 m start + 2 m/s x 2 s = 7 m: 1 m up the east side, facing north.
  const PersonState s = PersonStateAt(looper, w.terrain, 2.0);
  EXPECT_TRUE(s.T_world_person.translation().head<2>().isApprox(Eigen::Vector2d(6, 1), kTolM));
  EXPECT_NEAR(Yaw(s.T_world_person), kPi / 2, kTolM);
  // One lap (12 s) later it is back in the same place.
  EXPECT_TRUE(PersonStateAt(looper, w.terrain, 14.0).T_world_person.isApprox(s.T_world_person, 1e-9));
  // A negative speed walks the loop backwards: 1 m/s x 2 s from (0, 0), back along the closing side (0, 6) ->
  // (0, 0), is (0, 2), facing north.
  const PersonState b = PersonStateAt(w.people[2], w.terrain, 2.0);
  EXPECT_TRUE(b.T_world_person.translation().head<2>().isApprox(Eigen::Vector2d(0, 2), kTolM));
  EXPECT_NEAR(Yaw(b.T_world_person), kPi / 2, kTolM);
}

TEST(WalkingPeopleTest, AStandingPersonStaysAndDoesNotSwing) {
  const WorldDescription w = LoadWorldFromString(kWorld, "walkers.yaml");
  const WalkingPerson& p = w.people[3];
  for (double t : {0.0, 5.0, 100.0}) {
    const PersonState s = PersonStateAt(p, w.terrain, t);
    EXPECT_TRUE(s.T_world_person.translation().isApprox(Eigen::Vector3d(-5, -2.5, 0.5), kTolM)) << t;
    EXPECT_EQ(s.gait_phase_rad, 0.0);
  }
  EXPECT_TRUE(T_person_limb(p, WalkingPerson::Limb::kLeftLeg, 0.0).isApprox(Eigen::Isometry3d::Identity()));
}

TEST(WalkingPeopleTest, LegsAndArmsSwingOppositely) {
  const WorldDescription w = LoadWorldFromString(kWorld, "walkers.yaml");
  const WalkingPerson& p = w.people[0];
  const double phase = kPi / 2;  // full swing
  // The foot (0, 0.1, 0) of the left leg goes forward (+x), the right one back; the arms the other way round.
  const Eigen::Vector3d left_foot = T_person_limb(p, WalkingPerson::Limb::kLeftLeg, phase) * Eigen::Vector3d(0, 0.1, 0);
  const Eigen::Vector3d right_foot = T_person_limb(p, WalkingPerson::Limb::kRightLeg, phase) * Eigen::Vector3d(0, -0.1, 0);
  const Eigen::Vector3d left_hand = T_person_limb(p, WalkingPerson::Limb::kLeftArm, phase) * Eigen::Vector3d(0, 0.25, 0.8);
  EXPECT_GT(left_foot.x(), 0.2);
  EXPECT_LT(right_foot.x(), -0.2);
  EXPECT_LT(left_hand.x(), -0.1);
  EXPECT_NEAR(left_foot.x(), 0.9 * std::sin(p.leg_swing_rad), 1e-9);  // a 0.9 m leg about the hip
}

// The walking body is the static `person` object's (arms hanging): one body for both.
TEST(WalkingPeopleTest, BodyMatchesTheStaticPersonObject) {
  const WorldDescription w = LoadWorldFromString(R"(
materials: [{name: c}, {name: j}, {name: s}]
objects:
  - {kind: person, material: c, legs_material: j, skin_material: s, xy: [0, 0], height_m: 1.6}
)", "static.yaml");
  const std::vector<WalkingPerson::Part> body = PersonBody(1.6, w.FindMaterial("c"), w.FindMaterial("j"), w.FindMaterial("s"));
  ASSERT_EQ(body.size(), w.shapes.size());
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Shape& a = body[i].shape;
    const Shape& b = w.shapes[i];
    EXPECT_EQ(a.kind, b.kind) << i;
    EXPECT_EQ(a.material, b.material) << i;
    EXPECT_TRUE(a.T_world_shape.isApprox(b.T_world_shape, 1e-12)) << i;
    EXPECT_NEAR(a.radius_m, b.radius_m, 1e-12) << i;
    EXPECT_NEAR(a.half_height_m, b.half_height_m, 1e-12) << i;
    EXPECT_TRUE(a.half_extents_m.isApprox(b.half_extents_m, 1e-12)) << i;
  }
}

TEST(WalkingPeopleTest, PeopleAreNotStaticShapes) {
  const WorldDescription w = LoadWorldFromString(kWorld, "walkers.yaml");
  EXPECT_TRUE(w.shapes.empty());
  EXPECT_TRUE(w.objects.empty());
  std::vector<int> owner;
  const std::vector<Shape> shapes = PeopleShapesAt(w, 1.0, &owner);
  EXPECT_EQ(shapes.size(), 4 * w.people[0].body.size());
  ASSERT_EQ(owner.size(), shapes.size());
  EXPECT_EQ(owner.front(), 0);
  EXPECT_EQ(owner.back(), 3);
}

// The laser's view: a beam across the crosser's route hits its torso while it passes and misses it after.
TEST(WalkingPeopleTest, RayHitsTheWalkingPersonOnlyWhileItIsThere) {
  const WorldDescription w = LoadWorldFromString(kWorld, "walkers.yaml");
  const WorldRaycaster caster(w);
  auto cast = [&](double t_s) {
    std::vector<int> owner;
    const std::vector<Shape> shapes = PeopleShapesAt(w, t_s, &owner);
    const DynamicShapes people(shapes, owner);
    // From 5 m south of (3, 0), at the head's centre 1.65 m above the ground (z 0.5), looking north: the head
    // sphere (r 0.1 m; the arms swing below it).
    return caster.CastFirst(Eigen::Vector3d(3, -5, 2.15), Eigen::Vector3d::UnitY(), 30.0, &people);
  };
  const std::optional<RayHit> at3 = cast(3.0);
  ASSERT_TRUE(at3);
  EXPECT_NEAR(at3->range_m, 5.0 - 0.1, 1e-9);
  EXPECT_EQ(at3->dynamic_group, 0);
  EXPECT_EQ(at3->shape, -1);
  EXPECT_TRUE(at3->normal_world.isApprox(-Eigen::Vector3d::UnitY(), 1e-9));
  EXPECT_FALSE(cast(8.0));  // the crosser is at x = 8 by then; nothing else in the way
  // Without the dynamic shapes the beam sees the static world only (empty here).
  EXPECT_FALSE(caster.CastFirst(Eigen::Vector3d(3, -5, 2.15), Eigen::Vector3d::UnitY(), 30.0));
  EXPECT_FALSE(caster.CastFirst(Eigen::Vector3d(3, -5, 2.15), Eigen::Vector3d::UnitY(), 30.0, nullptr));
}

// A static wall in front of the person hides it; a person in front of the wall hides the wall.
TEST(WalkingPeopleTest, NearerOfStaticAndMovingWins) {
  const std::string world = std::string(kWorld) + R"(objects:
  - {kind: box, name: wall, xyz: [3, 2, 0], size: [20, 0.2, 2], material: clothes, on_ground: true}
)";
  const WorldDescription w = LoadWorldFromString(world, "walkers.yaml");
  const WorldRaycaster caster(w);
  std::vector<int> owner;
  const std::vector<Shape> shapes = PeopleShapesAt(w, 3.0, &owner);
  const DynamicShapes people(shapes, owner);
  const auto in_front = caster.CastFirst(Eigen::Vector3d(3, -5, 2.15), Eigen::Vector3d::UnitY(), 30.0, &people);
  ASSERT_TRUE(in_front);
  EXPECT_NEAR(in_front->range_m, 4.9, 1e-9);
  EXPECT_EQ(in_front->dynamic_group, 0);
  const auto behind = caster.CastFirst(Eigen::Vector3d(3, 5, 2.15), -Eigen::Vector3d::UnitY(), 30.0, &people);
  ASSERT_TRUE(behind);
  EXPECT_NEAR(behind->range_m, 5.0 - 2.1, 1e-9);  // the wall's north face at y = 2.1
  EXPECT_EQ(behind->dynamic_group, -1);
  EXPECT_GE(behind->shape, 0);
}

TEST(WalkingPeopleTest, OffsetRouteKeepsItsDistance) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {6, 0}, {6, 6}, {0, 6}};
  const std::vector<Eigen::Vector2d> inner = OffsetRoute(square, true, 1.0);  // left of counter-clockwise: inside
  ASSERT_EQ(inner.size(), 4u);
  EXPECT_TRUE(inner[0].isApprox(Eigen::Vector2d(1, 1), 1e-9));
  EXPECT_TRUE(inner[2].isApprox(Eigen::Vector2d(5, 5), 1e-9));
  const std::vector<Eigen::Vector2d> open = OffsetRoute({{0, 0}, {10, 0}}, false, -2.0);
  EXPECT_TRUE(open[0].isApprox(Eigen::Vector2d(0, -2), 1e-9));
  EXPECT_TRUE(open[1].isApprox(Eigen::Vector2d(10, -2), 1e-9));
}

TEST(WalkingPeopleTest, IncludedWorldsKeepTheirPeopleAndAddMore) {
  const std::filesystem::path dir = test_support::ProcessTempDir() / "include_people";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "base.yaml") << kWorld;
  std::ofstream(dir / "more.yaml") << "include: base.yaml\npeople:\n"
                                      "  - {name: extra, path: square, material: skin}\n";
  const WorldDescription w = LoadWorld(dir / "more.yaml");
  ASSERT_EQ(w.people.size(), 5u);
  EXPECT_EQ(w.people[0].name, "crosser");
  EXPECT_EQ(w.people[4].name, "extra");
  std::ofstream(dir / "clash.yaml") << "include: base.yaml\npeople:\n"
                                       "  - {name: looper, path: square, material: skin}\n";
  try {
    LoadWorld(dir / "clash.yaml");
    ADD_FAILURE() << "a duplicate name across the include loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "people[0].name") << e.what();
  }
}

void ExpectBad(const std::string& people, const std::string& key) {
  const std::string yaml = std::string(R"(
materials: [{name: clothes}]
terrain: {flat: {size: [20, 20], cell_m: 1.0}}
paths: [{name: lane, points: [[0, 0], [5, 0]]}]
people:
)") + people;
  try {
    LoadWorldFromString(yaml, "bad.yaml");
    ADD_FAILURE() << "loaded: " << people;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
  }
}

TEST(WalkingPeopleTest, BadPeopleNameFileLineAndKey) {
  ExpectBad("  - {path: lane, material: clothes, speed_mps: 4}\n", "people[0].speed_mps");
  ExpectBad("  - {path: lane, material: clothes, height_m: 3.5}\n", "people[0].height_m");
  ExpectBad("  - {path: nowhere, material: clothes}\n", "people[0].path");
  ExpectBad("  - {path: lane, material: clothes, mode: loop}\n", "people[0].mode");
  ExpectBad("  - {path: lane, material: clothes, mode: jog}\n", "people[0].mode");
  ExpectBad("  - {waypoints: [[0, 0]], material: clothes}\n", "people[0].waypoints");
  ExpectBad("  - {waypoints: [[0, 0], [0, 0.01]], material: clothes}\n", "people[0].waypoints");
  ExpectBad("  - {waypoints: [[0, 0], [50, 0]], material: clothes}\n", "people[0].waypoints");
  ExpectBad("  - {path: lane, material: velvet}\n", "people[0].material");
  ExpectBad("  - {path: lane, material: clothes, hat: true}\n", "people[0].hat");
  ExpectBad("  - {path: lane, material: clothes, closed: true}\n", "people[0].closed");
  ExpectBad("  - {path: lane, material: clothes, leg_swing_deg: 90}\n", "people[0].leg_swing_deg");
  ExpectBad("  - {path: lane, material: clothes, stride_m: 0}\n", "people[0].stride_m");
  ExpectBad("  - {path: lane, material: clothes, lateral_offset_m: 11}\n", "people[0].lateral_offset_m");
  ExpectBad("  - {name: a, path: lane, material: clothes}\n  - {name: a, path: lane, material: clothes}\n",
            "people[1].name");
  ExpectBad("  - {material: clothes}\n", "people[0]");
}

}  // namespace
}  // namespace simloc::sim
