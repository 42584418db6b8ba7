// Algorithm 1 and the level sweep frame on hand-built sweeps: the four cases of the paper's Fig. 8 (CO: a low
// wall before a far building; PCO: a wall taller than the sweep reaches; NCO: the underside of a bridge deck;
// UN: one return only), level and with roll, pitch and driving during the sweep.
#include "localizer/coag/coag_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "localizer/common/input_error.h"
#include "tests/localizer/test_support/coag_sweep_scene.h"

namespace simloc {
namespace {

using coag_test::Box;
using coag_test::MakeSweep;
using coag_test::SweepSpec;

constexpr double kTolerance = 1e-6;

SweepSpec CoScene() {  // a 1.2 m wall at 5 m, a tall building behind it at 15 m
  SweepSpec s;
  s.boxes = {{{5, -10, -1}, {5.5, 10, 1.2}}, {{15, -20, -1}, {20, 20, 30}}};
  return s;
}
SweepSpec PcoScene() {  // a wall at 5 m, 20 m high: the 45 deg sweep reaches ~5.5 m
  SweepSpec s;
  s.boxes = {{{5, -10, -1}, {6, 10, 20}}};
  return s;
}
SweepSpec NcoScene() {  // under a bridge deck (5-6 m high, to 10 m ahead), a low building at 15 m beyond it
  SweepSpec s;
  s.boxes = {{{-5, -10, 5.0}, {10, 10, 6.0}}, {{15, -20, -1}, {20, 20, 1.0}}};
  return s;
}
SweepSpec UnScene() {  // a bar at the laser's height, nothing else; 10 deg tilt steps: one return
  SweepSpec s;
  s.boxes = {{{5, -10, 0.2}, {5.2, 10, 1.1}}};
  s.tilt_step_deg = 10.0;
  s.tilt_to_deg = -40.0;
  return s;
}

CoagFeature OnlyFeature(const SweepSpec& spec, const CoagParams& params = {}) {
  const coag_test::Sweep sweep = MakeSweep(spec);
  const LevelSweep level = AssembleLevelSweep(sweep.scans, sweep.context, params.min_range_m);
  const std::vector<CoagFeature> f = ExtractCoagFeatures(level, params);
  EXPECT_EQ(f.size(), 1u);
  return f.empty() ? CoagFeature{} : f.front();
}

// A fan of beams over +-20 deg (under roll a beam's azimuth drifts with the tilt, so one beam would cross
// partitions); the feature of the partition [0, 2) deg straight ahead.
CoagFeature AheadFeature(SweepSpec spec, const CoagParams& params = {}) {
  spec.beam_angles_deg.clear();
  for (int a = -20; a <= 20; ++a) spec.beam_angles_deg.push_back(a);
  const coag_test::Sweep sweep = MakeSweep(spec);
  const LevelSweep level = AssembleLevelSweep(sweep.scans, sweep.context, params.min_range_m);
  for (const CoagFeature& f : ExtractCoagFeatures(level, params))
    if (f.phi_rad >= 0.0 && f.phi_rad < params.partition_rad) return f;
  ADD_FAILURE() << "no feature straight ahead";
  return {};
}

struct Attitude {
  double roll_deg, pitch_deg, drive_m;
};
class Fig8Cases : public ::testing::TestWithParam<Attitude> {
 protected:
  SweepSpec With(SweepSpec s) const {
    s.roll_rad = GetParam().roll_deg * M_PI / 180.0;
    s.pitch_rad = GetParam().pitch_deg * M_PI / 180.0;
    s.drive_m = GetParam().drive_m;
    return s;
  }
};

TEST_P(Fig8Cases, LowWallBeforeFarBuildingIsCO) {
  const CoagFeature f = AheadFeature(With(CoScene()));
  EXPECT_EQ(f.cls, CoagClass::kCO);
  EXPECT_NEAR(f.r_m, 5.0, 0.05);  // the nearest point stays on the low wall
  EXPECT_LT(f.z_m, 1.2 - 0.5 + 0.05);
}

TEST_P(Fig8Cases, TallWallIsPCO) {
  const CoagFeature f = AheadFeature(With(PcoScene()));
  EXPECT_EQ(f.cls, CoagClass::kPCO);
  EXPECT_NEAR(f.r_m, 5.0, 0.05);
  EXPECT_GT(f.z_m, 4.0);  // the nearest point moved up the wall with the tilt (line 17)
}

TEST_P(Fig8Cases, UndersideOfBridgeIsNCO) {
  const CoagFeature f = AheadFeature(With(NcoScene()));
  EXPECT_EQ(f.cls, CoagClass::kNCO);
  EXPECT_NEAR(f.z_m, 4.5, 0.1);  // on the deck's underside, 4.5 m above the laser
  EXPECT_LT(f.r_m, 5.5);
}

TEST_P(Fig8Cases, SingleReturnIsUN) {
  const CoagFeature f = OnlyFeature(With(UnScene()));
  EXPECT_EQ(f.cls, CoagClass::kUN);
  EXPECT_EQ(f.points_in_partition, 1);
}

// A continuous sweep alternates: every other half-sweep runs from 45 deg up down to level, so its scans arrive
// in the opposite time order. Algorithm 1 walks the tilts from level upwards either way (the paper's loop
// "for theta_tilt = 0 to theta_tilt,min"), so the downward half gives the same classes as the upward one.
SweepSpec Downward(SweepSpec s) {
  std::swap(s.tilt_from_deg, s.tilt_to_deg);
  return s;
}

TEST_P(Fig8Cases, ADownwardHalfSweepClassifiesLikeTheUpwardOne) {
  const CoagFeature co = AheadFeature(With(Downward(CoScene())));
  EXPECT_EQ(co.cls, CoagClass::kCO);  // in time order: the building first, then the nearer wall: PCO/NCO
  EXPECT_NEAR(co.r_m, 5.0, 0.05);
  const CoagFeature pco = AheadFeature(With(Downward(PcoScene())));
  EXPECT_EQ(pco.cls, CoagClass::kPCO);
  EXPECT_GT(pco.z_m, 4.0);  // the nearest point is the top of the surface, as in the upward sweep
  const CoagFeature nco = AheadFeature(With(Downward(NcoScene())));
  EXPECT_EQ(nco.cls, CoagClass::kNCO);  // in time order: the deck's underside recedes downwards: CO
  EXPECT_NEAR(nco.z_m, 4.5, 0.1);
  // The stricter tests see the same runs: the low wall stays CO (its run began at the first point, not
  // under an overhang) and the deck stays NCO.
  CoagParams strict;
  strict.overhang_run_is_nco = true;
  strict.min_co_run_points = 2;
  EXPECT_EQ(AheadFeature(With(Downward(CoScene())), strict).cls, CoagClass::kCO);
  EXPECT_EQ(AheadFeature(With(Downward(NcoScene())), strict).cls, CoagClass::kNCO);
}

INSTANTIATE_TEST_SUITE_P(LevelAndTilted, Fig8Cases,
                         ::testing::Values(Attitude{0, 0, 0}, Attitude{6, 0, 0}, Attitude{0, -5, 0},
                                           Attitude{4, 5, 0.6}));

TEST(LevelSweep, RollPitchAndDrivingPutAWallWhereItIs) {
  SweepSpec s = PcoScene();
  s.roll_rad = 0.08;
  s.pitch_rad = -0.1;
  s.drive_m = 0.8;
  const coag_test::Sweep sweep = MakeSweep(s);
  const LevelSweep level = AssembleLevelSweep(sweep.scans, sweep.context, 0.1);
  ASSERT_FALSE(level.points.empty());
  for (const SweepPoint& p : level.points) EXPECT_NEAR(p.p_level_m.x(), 5.0, kTolerance);
  // Without the attitude the wall leans and moves: the frame is no longer level.
  s.give_attitude = false;
  const coag_test::Sweep blind = MakeSweep(s);
  const LevelSweep wrong = AssembleLevelSweep(blind.scans, blind.context, 0.1);
  double worst = 0.0;
  for (const SweepPoint& p : wrong.points) worst = std::max(worst, std::abs(p.p_level_m.x() - 5.0));
  EXPECT_GT(worst, 0.3);
}

TEST(LevelSweep, DownwardStartSeesTheGroundAsCO) {
  // Section 3.3: the sweep may start below the horizon. Flat ground under a wall at 5 m: the ground point
  // hit first is the nearest and everything above it is farther.
  SweepSpec s;
  s.boxes = {{{-50, -50, -1}, {50, 50, -0.5}}, {{8, -10, -1}, {9, 10, 20}}};
  s.tilt_from_deg = 20.0;
  s.tilt_to_deg = -45.0;
  const CoagFeature f = AheadFeature(s);
  EXPECT_EQ(f.cls, CoagClass::kCO);
  EXPECT_NEAR(f.z_m, -1.0, 0.05);  // ground, 1 m below the laser
}

TEST(CoagFeatures, OnePointPerPartitionAcrossTheFan) {
  SweepSpec s = PcoScene();
  s.beam_angles_deg.clear();
  for (int a = -30; a <= 30; ++a) s.beam_angles_deg.push_back(a);
  const coag_test::Sweep sweep = MakeSweep(s);
  CoagParams params;
  const LevelSweep level = AssembleLevelSweep(sweep.scans, sweep.context, params.min_range_m);
  const std::vector<CoagFeature> f = ExtractCoagFeatures(level, params);
  // +-30 deg of beams: 30 partitions when level; tilted up to 45 deg the outer beams' azimuth opens to
  // atan(tan 30 / cos 45) = 39 deg, so up to 40.
  EXPECT_GE(f.size(), 30u);
  EXPECT_LE(f.size(), 41u);
  for (std::size_t i = 1; i < f.size(); ++i) EXPECT_LT(f[i - 1].partition, f[i].partition);
  // Wider partitions: fewer features.
  params.partition_rad = 10.0 * M_PI / 180.0;
  EXPECT_LE(ExtractCoagFeatures(level, params).size(), 8u);
}

TEST(CoagFeatures, EpsilonDecidesBetweenPcoAndCo) {
  // A wall that leans back 0.1 m per tilt step: within a 0.25 m margin it is one surface (PCO)...
  SweepSpec s;
  for (int k = 0; k < 12; ++k) s.boxes.push_back({{5.0 + 0.1 * k, -10, -1 + 0.4 * k}, {30, 10, -0.6 + 0.4 * k}});
  s.tilt_step_deg = 4.0;
  CoagParams params;
  params.epsilon_m = 0.25;
  EXPECT_EQ(OnlyFeature(s, params).cls, CoagClass::kPCO);
  // ...with a 1 cm margin the later points are farther: CO.
  params.epsilon_m = 0.01;
  EXPECT_EQ(OnlyFeature(s, params).cls, CoagClass::kCO);
}

TEST(CoagFeatures, TheBeamGoesToTheLowestPointOfTheNearestSurface) {
  // A wall at 5 m, 20 m high (PCO): line 17 moves the nearest point up the wall to the sweep's last point;
  // kRunLowest aims the beam at the lowest point of the same-r run (the tilt-0 point at laser height) instead.
  const coag_test::Sweep sweep = MakeSweep(PcoScene());
  const LevelSweep level = AssembleLevelSweep(sweep.scans, sweep.context, 0.1);
  CoagParams params;
  const std::vector<CoagFeature> lowest = ExtractCoagFeatures(level, params);
  ASSERT_EQ(lowest.size(), 1u);
  EXPECT_EQ(lowest[0].cls, CoagClass::kPCO);
  EXPECT_EQ(lowest[0].run_points, 46);
  EXPECT_NEAR(level.points[lowest[0].point].p_level_m.z(), 0.5 + 5.0, 0.05);     // tan 45 deg * 5 m
  EXPECT_NEAR(level.points[lowest[0].beam_point].p_level_m.z(), 0.5, 1e-6);        // tilt 0
  params.beam_point = CoagParams::BeamPoint::kNearest;
  const std::vector<CoagFeature> nearest = ExtractCoagFeatures(level, params);
  ASSERT_EQ(nearest.size(), 1u);
  EXPECT_EQ(nearest[0].beam_point, nearest[0].point);
  // Under a deck the run restarts at each nearer point (NCO): the beam stays on the last, nearest one.
  const coag_test::Sweep under = MakeSweep(NcoScene());
  const LevelSweep level_under = AssembleLevelSweep(under.scans, under.context, 0.1);
  const std::vector<CoagFeature> nco = ExtractCoagFeatures(level_under, CoagParams{});
  ASSERT_EQ(nco.size(), 1u);
  EXPECT_EQ(nco[0].cls, CoagClass::kNCO);
  EXPECT_EQ(nco[0].beam_point, nco[0].point);
}

TEST(CoagFeatures, ASurfaceHangingOverFreeSpaceStaysNcoWithTheStricterPcoTest) {
  // A tree crown's side seen from beside it: a face at 5 m from 3 m to 8 m high with nothing under it, a tall
  // building at 20 m beyond. The low tilts pass under the crown to the building; the first tilt that meets the
  // crown is a line 18-20 step (NCO); the tilts above it stay at r = 5 m, so lines 15-17 make it PCO like a
  // wall. An aerial map closes the crown down to the ground at its widest extent, not at this face.
  SweepSpec s;
  s.boxes = {{{5, -10, 3.0}, {9, 10, 8.0}}, {{20, -30, -1}, {25, 30, 40}}};
  CoagParams paper;
  const CoagFeature as_paper = OnlyFeature(s, paper);
  EXPECT_EQ(as_paper.cls, CoagClass::kPCO);
  EXPECT_TRUE(as_paper.overhang_run);
  EXPECT_NEAR(as_paper.r_m, 5.0, 0.05);
  CoagParams strict;
  strict.overhang_run_is_nco = true;
  EXPECT_EQ(OnlyFeature(s, strict).cls, CoagClass::kNCO);
  // A wall standing on the ground is still PCO, and the low wall before a building still CO.
  const CoagFeature wall = OnlyFeature(PcoScene(), strict);
  EXPECT_EQ(wall.cls, CoagClass::kPCO);
  EXPECT_FALSE(wall.overhang_run);
  EXPECT_EQ(OnlyFeature(CoScene(), strict).cls, CoagClass::kCO);
}

TEST(CoagFeatures, ACoSurfaceSeenByOneTiltOnlyIsUnWithMinCoRunPoints) {
  // Ground rising ahead (a grazing hit of the level beam at ~10 m), a building at 20 m: the ground point is the
  // nearest and every tilt above it is farther, so the paper calls it CO with a run of one point.
  SweepSpec s;
  for (int k = 0; k < 20; ++k) s.boxes.push_back({{8.0 + 0.5 * k, -10, -1}, {20, 10, -0.1 + 0.06 * k}});
  s.boxes.push_back({{20, -30, -1}, {25, 30, 40}});
  CoagParams paper;
  const CoagFeature ground = OnlyFeature(s, paper);
  EXPECT_EQ(ground.cls, CoagClass::kCO);
  EXPECT_EQ(ground.run_points, 1);
  CoagParams strict;
  strict.min_co_run_points = 2;
  EXPECT_EQ(OnlyFeature(s, strict).cls, CoagClass::kUN);
  // The 1.2 m wall at 5 m is hit by 9 tilts: still CO.
  const CoagFeature low_wall = OnlyFeature(CoScene(), strict);
  EXPECT_EQ(low_wall.cls, CoagClass::kCO);
  EXPECT_GE(low_wall.run_points, 2);
}

// The beam-path test (session 10). A wall 20 m high at 8.2 m ahead (PCO; its beam goes to the tilt-0 point at
// the laser's height) and, beside the beams of the partition straight ahead, a canopy from 3 to 5 m high over
// x 2-6.5 m, y 0.2-3 m: the partition's own beams (0 and 1 deg) pass under it without touching it, the beams
// 5 deg and more to the left meet its underside. An aerial map closes the canopy down to the ground, so the
// wall beam would end in its column.
SweepSpec WallBeyondCanopy(bool canopy) {
  SweepSpec s;
  s.boxes = {{{8.2, -10, -1}, {9, 10, 20}}};
  if (canopy) s.boxes.push_back({{2, 0.2, 3.0}, {6.5, 3, 5.0}});
  return s;
}
CoagParams PathTest() {
  CoagParams p;
  p.under_surface_is_nco = true;
  p.under_surface_cell_m = 1.0;  // the path (y 0-0.15 m) and the canopy's edge (y 0.2-0.6 m) share cells
  return p;
}

TEST(CoagFeatures, ABeamUnderACanopyTheSweepSawBecomesNcoWithThePathTest) {
  const CoagFeature paper = AheadFeature(WallBeyondCanopy(true));
  EXPECT_EQ(paper.cls, CoagClass::kPCO);  // Algorithm 1 judges the point: the wall
  EXPECT_FALSE(paper.under_surface);
  const CoagFeature tested = AheadFeature(WallBeyondCanopy(true), PathTest());
  EXPECT_EQ(tested.cls, CoagClass::kNCO);
  EXPECT_TRUE(tested.under_surface);
  // A clearance above the highest canopy point over the path (its side face to 5 m, 4.5 m over the beam) keeps it.
  CoagParams high = PathTest();
  high.under_surface_clearance_m = 4.6;
  EXPECT_EQ(AheadFeature(WallBeyondCanopy(true), high).cls, CoagClass::kPCO);
  // A grid that ends before the canopy knows nothing of it.
  CoagParams small = PathTest();
  small.under_surface_radius_m = 1.5;
  EXPECT_EQ(AheadFeature(WallBeyondCanopy(true), small).cls, CoagClass::kPCO);
}

TEST(CoagFeatures, TheSameBeamWithoutACanopyIsKeptByThePathTest) {
  const CoagFeature f = AheadFeature(WallBeyondCanopy(false), PathTest());
  EXPECT_EQ(f.cls, CoagClass::kPCO);
  EXPECT_FALSE(f.under_surface);
  // The wall's own upper points (up to 8 m above its beam) are in the beam point's column: they do not count.
  EXPECT_EQ(OnlyFeature(PcoScene(), PathTest()).cls, CoagClass::kPCO);
  EXPECT_EQ(OnlyFeature(CoScene(), PathTest()).cls, CoagClass::kCO);
}

TEST(CoagFeatures, ABeamToAPointOnTheCanopyIsKeptByThePathTest) {
  // A low crown ahead: its face at 5.2 m from 1 m to 6 m high, nothing under it, a building at 20 m beyond.
  // The beam goes to the face itself (PCO, the paper's tests); nothing was seen above its path before the face.
  SweepSpec s;
  s.boxes = {{{5.2, -3, 1.0}, {9, 3, 6.0}}, {{20, -30, -1}, {25, 30, 40}}};
  const CoagFeature paper = AheadFeature(s);
  ASSERT_EQ(paper.cls, CoagClass::kPCO);
  const CoagFeature tested = AheadFeature(s, PathTest());
  EXPECT_EQ(tested.cls, CoagClass::kPCO);
  EXPECT_FALSE(tested.under_surface);
  EXPECT_NEAR(tested.r_m, 5.2, 0.05);
}

TEST(CoagFeatures, TheSpreadCarriesACanopySeenAheadOverTheSideBeamsPath) {
  // A 2 m wall 7 m to the left and a canopy from 3 to 5 m high over x 1.5-5 m, y 1-6 m. The beam along the
  // tilt axis (90 deg) passes under the canopy to the wall but cannot see above itself; the forward beams see
  // the canopy's underside from x ~2.6 m on, not over the side beam's path (x = 0).
  SweepSpec s;
  s.boxes = {{{-10, 7, -1}, {10, 7.5, 2}}, {{1.5, 1, 3.0}, {5, 6, 5.0}}};
  s.beam_angles_deg.clear();
  for (int a = 0; a <= 90; ++a) s.beam_angles_deg.push_back(a);
  auto side = [&](const CoagParams& params) {
    const coag_test::Sweep sweep = MakeSweep(s);
    const LevelSweep level = AssembleLevelSweep(sweep.scans, sweep.context, params.min_range_m);
    for (const CoagFeature& f : ExtractCoagFeatures(level, params))
      if (std::abs(f.phi_rad - M_PI / 2) < 0.01) return f;
    ADD_FAILURE() << "no feature at 90 deg";
    return CoagFeature{};
  };
  CoagParams own_cells;
  own_cells.under_surface_is_nco = true;
  const CoagFeature kept = side(own_cells);
  EXPECT_EQ(kept.cls, CoagClass::kPCO);
  EXPECT_NEAR(kept.r_m, 7.0, 0.05);
  CoagParams spread = own_cells;
  spread.under_surface_spread_m = 2.5;
  const CoagFeature dropped = side(spread);
  EXPECT_EQ(dropped.cls, CoagClass::kNCO);
  EXPECT_TRUE(dropped.under_surface);
  // The spread never brings the wall's own top over its beam's path: the wall alone keeps its beam.
  s.boxes.pop_back();
  EXPECT_EQ(side(spread).cls, CoagClass::kPCO);
}

TEST(CoagFeatures, APcoRunThatDoesNotRiseIsUnWithMinPcoRise) {
  // A 2 m wall 7 m to the left, seen by the beam along the tilt axis (90 deg): every tilt re-measures the same
  // horizontal ray, so lines 15-17 make it PCO with a run of 46 points that does not rise.
  SweepSpec side;
  side.boxes = {{{-10, 7, -1}, {10, 7.5, 2}}};
  side.beam_angles_deg = {90.0};
  CoagParams paper;
  const CoagFeature f = OnlyFeature(side, paper);
  EXPECT_EQ(f.cls, CoagClass::kPCO);
  EXPECT_EQ(f.run_points, 46);
  EXPECT_NEAR(f.run_rise_deg, 0.0, 1e-4);
  CoagParams rise;
  rise.min_pco_rise_deg = 0.5;
  EXPECT_EQ(OnlyFeature(side, rise).cls, CoagClass::kUN);
  // The wall ahead rises with the tilt (45 deg): still PCO.
  const CoagFeature ahead = OnlyFeature(PcoScene(), rise);
  EXPECT_EQ(ahead.cls, CoagClass::kPCO);
  EXPECT_GT(ahead.run_rise_deg, 40.0);
}

TEST(CoagParams, BadValuesThrow) {
  CoagParams p;
  p.epsilon_m = 0.0;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = CoagParams{};
  p.partition_rad = -1.0;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = CoagParams{};
  p.use_class = {false, false, false, false};
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = CoagParams{};
  p.min_co_run_points = 0;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = CoagParams{};
  p.under_surface_cell_m = 0.0;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = CoagParams{};
  p.under_surface_clearance_m = -0.1;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = CoagParams{};
  p.under_surface_end_margin_m = std::nan("");
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = CoagParams{};
  p.under_surface_radius_m = 0.1;  // smaller than a cell
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = CoagParams{};
  p.min_pco_rise_deg = 91.0;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = CoagParams{};
  p.under_surface_spread_m = -1.0;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
}

TEST(LevelSweep, ContextMustMatchTheScans) {
  const coag_test::Sweep sweep = MakeSweep(PcoScene());
  UpdateContext bad = sweep.context;
  bad.scans.pop_back();
  EXPECT_THROW(AssembleLevelSweep(sweep.scans, bad, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace simloc
