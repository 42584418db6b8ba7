// The COAG measurement model on a tiny elevation map made of the top surfaces of a box scene (what an aerial
// survey keeps), while the sweep sees the scene from the ground, under a bridge deck too: the CO and PCO beams
// match the map, the NCO beams (the deck's underside) do not, and the model prefers the true pose.
#include "localizer/coag/coag_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "localizer/map/elevation_map.h"
#include "localizer/mcl/localizer_factory.h"
#include "tests/localizer/test_support/coag_sweep_scene.h"

namespace simloc {
namespace {

using coag_test::Box;

std::vector<Box> Scene() {
  return {
      {{-30, -30, -1}, {40, 30, 0}},     // ground
      {{3, 1, 8}, {10, 8, 9}},           // bridge deck ahead on the left, open below
      {{12, -12, -1}, {16, 12, 6}},      // building ahead
      {{-10, -7, -1}, {10, -6.5, 1}},    // low wall on the right...
      {{-15, -20, -1}, {15, -15, 10}},   // ...with a tall building behind it
      {{-12, 10, -1}, {-8, 14, 3}},      // block on the left rear
  };
}

// The aerial view: the highest top of every box over each cell centre, 0.25 m cells.
std::shared_ptr<const ElevationMap> AerialMap(const std::vector<Box>& boxes) {
  MapGrid grid;
  grid.cell_m = 0.25;
  grid.origin_x_m = -30;
  grid.origin_y_m = -30;
  grid.cols = 280;
  grid.rows = 240;
  std::vector<float> h(grid.NumCells(), 0.0f);
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.cols; ++i) {
      const double x = grid.origin_x_m + (i + 0.5) * grid.cell_m, y = grid.origin_y_m + (j + 0.5) * grid.cell_m;
      float top = -1.0f;
      for (const Box& b : boxes)
        if (x >= b.lo[0] && x <= b.hi[0] && y >= b.lo[1] && y <= b.hi[1]) top = std::max(top, float(b.hi[2]));
      h[static_cast<std::size_t>(j) * grid.cols + i] = top;
    }
  return std::make_shared<ElevationMap>(grid, std::move(h));
}

coag_test::Sweep GroundSweep() {
  coag_test::SweepSpec spec;
  spec.boxes = Scene();
  spec.beam_angles_deg.clear();
  for (int a = -90; a <= 90; ++a) spec.beam_angles_deg.push_back(a);
  return coag_test::MakeSweep(spec);
}

BeamModelParams Params() {
  BeamModelParams p = CoagBeamModelParams();
  p.threads = 1;
  return p;
}

ParticleSet Poses(const std::vector<Particle>& poses) {
  ParticleSet set;
  set.Resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) set.Set(i, poses[i]);
  return set;
}

double MeanAbsError(const BeamSet& beams, const std::vector<float>& predicted, int cls) {
  double sum = 0;
  int n = 0;
  for (std::size_t j = 0; j < beams.size(); ++j) {
    if (cls >= 0 && beams.label[j] != cls) continue;
    sum += std::abs(beams.range_m[j] - predicted[j]);
    ++n;
  }
  return n ? sum / n : std::nan("");
}

TEST(CoagModel, SelectsOnlyTheUsedClassesAsLabelledBeams) {
  const auto map = AerialMap(Scene());
  const coag_test::Sweep sweep = GroundSweep();
  const CoagModel model(map, Params(), CoagParams{});
  const BeamSet beams = model.SelectBeams(sweep.scans, sweep.context);
  ASSERT_GT(beams.size(), 20u);
  for (std::size_t j = 0; j < beams.size(); ++j) {
    EXPECT_TRUE(beams.label[j] == int(CoagClass::kCO) || beams.label[j] == int(CoagClass::kPCO));
    EXPECT_NEAR(beams.direction_base[j].norm(), 1.0, 1e-9);
  }
  CoagParams nco_only;
  nco_only.use_class = {false, false, true, false};
  const BeamSet nco = CoagModel(map, Params(), nco_only).SelectBeams(sweep.scans, sweep.context);
  ASSERT_GT(nco.size(), 5u);  // the deck's underside
  for (std::size_t j = 0; j < nco.size(); ++j) EXPECT_EQ(nco.label[j], int(CoagClass::kNCO));
}

TEST(CoagModel, CoAndPcoMatchTheAerialMapAndNcoDoesNot) {
  const auto map = AerialMap(Scene());
  const coag_test::Sweep sweep = GroundSweep();
  const CoagSweepResult all = ClassifySweep(sweep.scans, sweep.context, CoagParams{});
  BeamModelParams untruncated = Params();
  untruncated.truncate_sigmas = 0;
  const BeamModel cast(map, untruncated);
  std::vector<float> predicted(all.beams.size());
  cast.PredictRanges(all.beams, Poses({Particle{}}), predicted);
  const double co = MeanAbsError(all.beams, predicted, int(CoagClass::kCO));
  const double pco = MeanAbsError(all.beams, predicted, int(CoagClass::kPCO));
  const double nco = MeanAbsError(all.beams, predicted, int(CoagClass::kNCO));
  EXPECT_LT(co, 0.5);
  EXPECT_LT(pco, 0.5);
  EXPECT_GT(nco, 3.0);
}

TEST(CoagModel, RunLowestBeamHitsAWallWhoseTopTheSurveyLowered) {
  // A wall at 5 m, 3 m high, with a 1 m railing on top that the survey missed and a top the survey lowered by
  // 0.3 m (what a DSM's smoothing does to an edge): the map column ends at 2.7 m. The nearest point is the
  // top of the railing, and its beam passes over the map's column (predicted at maximum range); the beam to
  // the lowest point of the same surface hits the column's face at the measured range.
  std::vector<Box> world = {{{-30, -30, -1}, {40, 30, 0}}, {{5, -10, -1}, {5.5, 10, 4}}};
  std::vector<Box> surveyed = {{{-30, -30, -1}, {40, 30, 0}}, {{5, -10, -1}, {5.5, 10, 2.7}}};
  coag_test::SweepSpec spec;
  spec.boxes = world;
  const coag_test::Sweep sweep = coag_test::MakeSweep(spec);
  const auto map = AerialMap(surveyed);
  BeamModelParams untruncated = Params();
  untruncated.truncate_sigmas = 0;
  const BeamModel cast(map, untruncated);
  for (const auto point : {CoagParams::BeamPoint::kNearest, CoagParams::BeamPoint::kRunLowest}) {
    CoagParams params;
    params.beam_point = point;
    const CoagSweepResult r = ClassifySweep(sweep.scans, sweep.context, params);
    ASSERT_EQ(r.beams.size(), 1u);
    EXPECT_EQ(r.beams.label[0], int(CoagClass::kPCO));
    std::vector<float> predicted(1);
    cast.PredictRanges(r.beams, Poses({Particle{}}), predicted);
    if (point == CoagParams::BeamPoint::kNearest) {
      EXPECT_GT(predicted[0], 20.0f);  // over the lowered top
    } else {
      EXPECT_NEAR(predicted[0], r.beams.range_m[0], 0.05);
    }
  }
}

TEST(CoagModel, TruePoseScoresBestAndTheFactoryBuildsIt) {
  const auto map = AerialMap(Scene());
  const coag_test::Sweep sweep = GroundSweep();
  const CoagModel model(map, Params(), CoagParams{});
  const ParticleSet poses = Poses({Particle{}, Particle{1, 0, 0, 0, 0, 0, 0}, Particle{-1, 0, 0, 0, 0, 0, 0},
                                   Particle{0, 1, 0, 0, 0, 0, 0}, Particle{0, -1, 0, 0, 0, 0, 0},
                                   Particle{0, 0, 0, 0, 0, 0.1, 0}});
  std::vector<double> ll(poses.size());
  model.LogLikelihoods(model.SelectBeams(sweep.scans, sweep.context), poses, ll);
  for (std::size_t i = 1; i < ll.size(); ++i) EXPECT_GT(ll[0], ll[i] + 1.0) << "pose " << i;

  LocalizerSpec spec;
  spec.algorithm = "coag";
  spec.mcl.beam = Params();
  spec.mcl.update_trigger = MclParams::UpdateTrigger::kSweep;
  spec.mcl.max_scans_per_update = 100;
  EXPECT_NE(MakeLocalizer(spec, map), nullptr);
}

}  // namespace
}  // namespace simloc
