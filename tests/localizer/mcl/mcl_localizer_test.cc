// MclLocalizer through its message interface: update scheduling by odometry distance, diagnostics, the
// estimate carried forward by odometry, global localization in a small room, and byte-identical results for
// any thread count.
#include "localizer/mcl/mcl_localizer.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>
#include <numbers>
#include <random>
#include <utility>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/map/mls_map.h"
#include "localizer/models/beam_model.h"
#include "localizer/models/likelihood_field_model.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc {
namespace {

using testing::BoxWorldMap;

struct DriveResult {
  std::vector<UpdateDiagnostics> diagnostics;
  PoseEstimate estimate;
  Eigen::Isometry3d truth;
  ParticleSet particles;
};

struct DriveOptions {
  const Map* scan_map = nullptr;  // the world the scans come from; nullptr: the localizer's map
  int kidnap_at = -1;             // before this scan the true robot jumps to kidnap_to (odometry sees nothing)
  Eigen::Isometry3d kidnap_to = Eigen::Isometry3d::Identity();
};

// Drives a rectangle-ish loop in the room: 0.05 m per scan, turning at the corners.
DriveResult Drive(MclLocalizer& mcl, const Map& map, int scans, Eigen::Isometry3d truth, const DriveOptions& options = {}) {
  const Map& world = options.scan_map ? *options.scan_map : map;
  std::mt19937_64 sim_rng(99);
  Eigen::Isometry3d odom = Eigen::Isometry3d::Identity();
  DriveResult out;
  for (int k = 0; k < scans; ++k) {
    const double t = 0.1 * k;
    const double turn = (k % 60 == 59) ? std::numbers::pi / 2 : 0.0;
    const Eigen::Isometry3d step = MakePose(0.05, 0, 0, 0, 0, turn);
    if (k == options.kidnap_at) truth = options.kidnap_to;
    truth = truth * step;
    // Odometry: 2 % long and slightly curved.
    odom = odom * MakePose(0.051, 0.0005, 0, 0, 0, turn * 1.02);
    Odometry o;
    o.stamp_s = t;
    o.T_odom_base = odom;
    mcl.OnOdometry(o);
    mcl.OnLaserScan(testing::SimulateScan(world, truth, MakePose(0.1, 0, 0.5, 0, 0, 0), &sim_rng, t));
    auto d = mcl.TakeDiagnostics();
    out.diagnostics.insert(out.diagnostics.end(), d.begin(), d.end());
  }
  out.estimate = mcl.Estimate();
  out.truth = truth;
  out.particles = mcl.particles();
  return out;
}

MclParams TrackingParams(const Eigen::Isometry3d& start) {
  MclParams p;
  p.filter.num_particles = 300;
  p.filter.seed = 5;
  p.filter.terrain.use_imu_attitude = false;
  p.beam.max_beams = 30;
  p.T_world_base_init = start;
  p.init_sigma_xy_m = 0.2;
  p.init_sigma_yaw_rad = DegToRad(5);
  p.sensing.tilt_rad = DegToRad(-3);
  return p;
}

TEST(MclLocalizerTest, TracksARoomLoopAndSchedulesUpdatesByDistance) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const Eigen::Isometry3d start = MakePose(3, 2, 0, 0, 0, 0);
  MclLocalizer mcl(map, TrackingParams(start));
  ASSERT_TRUE(mcl.NextRequest().tilt_rad.has_value());
  EXPECT_EQ(*mcl.NextRequest().tilt_rad, DegToRad(-3));
  const DriveResult r = Drive(mcl, *map, 200, start);
  // 0.05 m per scan and update_min_trans 0.15 m: an update every third scan, plus the first scan.
  EXPECT_NEAR(static_cast<double>(r.diagnostics.size()), 200 / 3.0, 3.0);
  for (const auto& d : r.diagnostics) {
    EXPECT_EQ(d.num_particles, 300);
    EXPECT_GT(d.effective_sample_size, 0.0);
    EXPECT_LE(d.weight_entropy, std::log(300.0) + 1e-9);
  }
  ASSERT_TRUE(r.estimate.valid);
  EXPECT_LT((r.estimate.T_world_base.translation() - r.truth.translation()).norm(), 0.2);
  const double yaw_err = WrapAngle(RpyFromRotation(r.estimate.T_world_base.linear()).yaw_rad -
                                   RpyFromRotation(r.truth.linear()).yaw_rad);
  EXPECT_LT(std::abs(yaw_err), DegToRad(3));
}

TEST(MclLocalizerTest, IdenticalForAnyThreadCount) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const Eigen::Isometry3d start = MakePose(3, 2, 0, 0, 0, 0);
  MclParams p = TrackingParams(start);
  p.beam.threads = 1;
  MclLocalizer one(map, p);
  p.beam.threads = 2;
  MclLocalizer two(map, p);
  const DriveResult a = Drive(one, *map, 40, start), b = Drive(two, *map, 40, start);
  EXPECT_EQ(a.particles.x_m, b.particles.x_m);
  EXPECT_EQ(a.particles.yaw_rad, b.particles.yaw_rad);
  EXPECT_EQ(a.particles.log_weight, b.particles.log_weight);
}

// Global start over the whole room: 8,000 particles, 20 beams.
MclParams GlobalParams() {
  MclParams p = TrackingParams(Eigen::Isometry3d::Identity());
  p.init = MclParams::InitMode::kGlobal;
  p.filter.num_particles = 8000;
  p.beam.max_beams = 20;
  return p;
}

TEST(MclLocalizerTest, GlobalLocalizationInTheRoom) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MclParams p = GlobalParams();
  MclLocalizer mcl(map, p);
  const Eigen::Isometry3d start = MakePose(3, 2, 0, 0, 0, 0);
  const DriveResult r = Drive(mcl, *map, 150, start);
  EXPECT_LT((r.estimate.T_world_base.translation() - r.truth.translation()).norm(), 0.3);
  int within = 0;
  for (std::size_t i = 0; i < r.particles.size(); ++i)
    within += std::hypot(r.particles.x_m[i] - r.truth.translation().x(), r.particles.y_m[i] - r.truth.translation().y()) < 1.0;
  EXPECT_GT(within / 8000.0, 0.95);
}

TEST(MclLocalizerTest, ObserverSeesEveryUpdate) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const Eigen::Isometry3d start = MakePose(3, 2, 0, 0, 0, 0);
  MclLocalizer mcl(map, TrackingParams(start));
  int seen = 0;
  mcl.SetUpdateObserver([&](const UpdateDiagnostics& d, const ParticleSet& s, const PoseEstimate& e) {
    EXPECT_EQ(d.update_index, seen++);
    EXPECT_EQ(s.size(), 300u);
    EXPECT_TRUE(e.valid);
  });
  Drive(mcl, *map, 30, start);
  EXPECT_EQ(seen, mcl.update_count());
  EXPECT_GT(seen, 5);
}

// Records the scans of every update instead of scoring them.
class RecordingModel final : public MeasurementModel {
 public:
  explicit RecordingModel(std::vector<std::vector<LaserScan>>* calls) : calls_(calls) {}
  BeamSet SelectBeams(std::span<const LaserScan> scans) const override {
    calls_->emplace_back(scans.begin(), scans.end());
    return BeamSetFromScans(scans);
  }
  void PredictRanges(const BeamSet&, const ParticleSet&, std::span<float> out) const override {
    std::fill(out.begin(), out.end(), 0.0f);
  }
  void ScoreBeams(const BeamSet&, std::span<const float>, std::span<double> out) const override {
    std::fill(out.begin(), out.end(), 0.0);
  }
  std::string Name() const override { return "recording"; }

 private:
  std::vector<std::vector<LaserScan>>* calls_;
};

// Odometry straight ahead, step_m per scan, and an empty scan (stamped like the odometry) after each reading.
void DriveStraight(MclLocalizer& mcl, int scans, double step_m, double period_s, const Eigen::Isometry3d& T_base_laser) {
  for (int k = 0; k < scans; ++k) {
    Odometry o;
    o.stamp_s = period_s * k;
    o.T_odom_base = MakePose(step_m * k, 0, 0, 0, 0, 0);
    mcl.OnOdometry(o);
    LaserScan scan;
    scan.stamp_s = o.stamp_s;
    scan.T_base_laser = T_base_laser;
    mcl.OnLaserScan(scan);
  }
}

TEST(MclLocalizerTest, KeptScansReachTheUpdateInItsBaseFrame) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MclParams p = TrackingParams(MakePose(3, 2, 0, 0, 0, 0));
  p.max_scans_per_update = 16;
  std::vector<std::vector<LaserScan>> calls;
  MclLocalizer mcl(map, p, std::make_unique<RecordingModel>(&calls));
  const Eigen::Isometry3d T_base_laser = MakePose(0.1, 0, 0.5, 0, 0, 0);
  // Straight ahead 0.04 m per scan: updates at 0 and then every 0.16 m (4 scans), 3 kept scans each.
  DriveStraight(mcl, 9, 0.04, 0.1, T_base_laser);
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[0].size(), 1u);
  for (int u = 1; u <= 2; ++u) {
    ASSERT_EQ(calls[u].size(), 4u) << "update " << u;
    for (int s = 0; s < 4; ++s) {
      // A scan taken (3 - s) steps before the update sees its laser that far behind the base now.
      const Eigen::Isometry3d& T = calls[u][s].T_base_laser;
      EXPECT_NEAR(T.translation().x(), 0.1 - 0.04 * (3 - s), 1e-12) << "update " << u << " scan " << s;
      EXPECT_NEAR(T.translation().z(), 0.5, 1e-12);
      EXPECT_NEAR(calls[u][s].stamp_s, 0.1 * (4 * (u - 1) + 1 + s), 1e-12);
    }
  }
}

TEST(MclLocalizerTest, KeptScansAreThinnedEvenlyToTheCap) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MclParams p = TrackingParams(MakePose(3, 2, 0, 0, 0, 0));
  p.max_scans_per_update = 5;
  p.update_min_trans_m = 1.0;
  std::vector<std::vector<LaserScan>> calls;
  MclLocalizer mcl(map, p, std::make_unique<RecordingModel>(&calls));
  // 0.01 m per scan: the second update comes 100 scans after the first, far more than the cap.
  DriveStraight(mcl, 101, 0.01, 0.01, Eigen::Isometry3d::Identity());
  ASSERT_EQ(calls.size(), 2u);
  ASSERT_LE(calls[1].size(), 5u);
  ASSERT_GE(calls[1].size(), 3u);
  // Oldest first, ending with the triggering scan, spread over the interval rather than bunched at its end.
  for (std::size_t s = 1; s < calls[1].size(); ++s) EXPECT_LT(calls[1][s - 1].stamp_s, calls[1][s].stamp_s);
  EXPECT_NEAR(calls[1].back().stamp_s, 1.0, 1e-12);
  EXPECT_LT(calls[1].front().stamp_s, 0.1);
}

// A dead laser (every beam flagged invalid) is no evidence: no update scores a beam, and the estimate follows
// the odometry instead of being pulled towards open space by "max readings". With one beam fewer than
// min_beams_per_update valid the update does not correct either; with enough it does.
TEST(MclLocalizerTest, InvalidBeamsAreNoEvidenceAndTooFewValidBeamsDoNoCorrection) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const Eigen::Isometry3d start = MakePose(3, 2, 0, 0, 0, 0);
  const auto drive = [&](int valid_beams) {
    MclLocalizer mcl(map, TrackingParams(start));
    std::mt19937_64 sim_rng(99);
    Eigen::Isometry3d truth = start, odom = Eigen::Isometry3d::Identity();
    std::vector<UpdateDiagnostics> diagnostics;
    for (int k = 0; k < 40; ++k) {
      truth = truth * MakePose(0.05, 0, 0, 0, 0, 0);
      odom = odom * MakePose(0.051, 0.0005, 0, 0, 0, 0);
      Odometry o;
      o.stamp_s = 0.1 * k;
      o.T_odom_base = odom;
      mcl.OnOdometry(o);
      LaserScan scan = testing::SimulateScan(*map, truth, MakePose(0.1, 0, 0.5, 0, 0, 0), &sim_rng, 0.1 * k);
      // Keep `valid_beams` evenly spread beams, flag the rest invalid.
      std::vector<int> keep = SelectBeams(static_cast<int>(scan.ranges_m.size()), valid_beams);
      if (valid_beams == 0) keep.clear();
      std::vector<uint8_t> flags(scan.max_range.size(), LaserScan::kBeamInvalid);
      for (int b : keep) flags[b] = scan.max_range[b];
      scan.max_range = flags;
      mcl.OnLaserScan(scan);
      for (const UpdateDiagnostics& d : mcl.TakeDiagnostics()) diagnostics.push_back(d);
    }
    return std::make_pair(diagnostics, (mcl.Estimate().T_world_base.translation() - truth.translation()).norm());
  };
  const int threshold = MclParams{}.min_beams_per_update;
  for (int valid : {0, threshold - 1}) {
    const auto [diagnostics, error_m] = drive(valid);
    ASSERT_GT(diagnostics.size(), 5u);
    for (const UpdateDiagnostics& d : diagnostics) EXPECT_EQ(d.beams, 0) << "valid beams " << valid;
    // Odometry alone is 2 % long over 2 m (4 cm) plus its sideways drift; the start spread adds a little.
    EXPECT_LT(error_m, 0.2) << "valid beams " << valid;
  }
  const auto [diagnostics, error_m] = drive(30);
  for (std::size_t i = 0; i < diagnostics.size(); ++i) EXPECT_GT(diagnostics[i].beams, 0) << "update " << i;
  EXPECT_LT(error_m, 0.1);
}

TEST(MclLocalizerTest, OneScanPerUpdateByDefault) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  std::vector<std::vector<LaserScan>> calls;
  MclLocalizer mcl(map, TrackingParams(MakePose(3, 2, 0, 0, 0, 0)), std::make_unique<RecordingModel>(&calls));
  Drive(mcl, *map, 30, MakePose(3, 2, 0, 0, 0, 0));
  ASSERT_FALSE(calls.empty());
  for (const auto& c : calls) EXPECT_EQ(c.size(), 1u);
}

TEST(MclLocalizerTest, SwitchesToTheConvergedModelOnceTheParticlesAgree) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MclParams p = GlobalParams();
  p.beam.sigma_m = 0.4;
  p.beam.log_likelihood_scale = 0.2;
  p.converged = ConvergedSwitch{};
  p.converged->max_spread_m = 0.3;
  const Eigen::Isometry3d start = MakePose(3, 2, 0, 0, 0, 0);
  MclLocalizer switching(map, p);
  const DriveResult r = Drive(switching, *map, 150, start);
  // Off while the particles are spread over the room, then on for good.
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_FALSE(r.diagnostics.front().converged_model);
  EXPECT_TRUE(r.diagnostics.back().converged_model);
  for (std::size_t i = 1; i < r.diagnostics.size(); ++i)
    EXPECT_GE(r.diagnostics[i].converged_model, r.diagnostics[i - 1].converged_model) << "update " << i;
  EXPECT_LT((r.estimate.T_world_base.translation() - r.truth.translation()).norm(), 0.3);
  // The sharp model leaves the set tighter than the tempered one does on the same drive.
  p.converged.reset();
  MclLocalizer tempered(map, p);
  const DriveResult t = Drive(tempered, *map, 150, start);
  for (const auto& d : t.diagnostics) EXPECT_FALSE(d.converged_model);
  auto spread = [](const ParticleSet& s) {
    double mx = 0, my = 0, v = 0;
    for (std::size_t i = 0; i < s.size(); ++i) mx += s.x_m[i] / s.size(), my += s.y_m[i] / s.size();
    for (std::size_t i = 0; i < s.size(); ++i) v += (std::pow(s.x_m[i] - mx, 2) + std::pow(s.y_m[i] - my, 2)) / s.size();
    return std::sqrt(v);
  };
  EXPECT_LT(spread(r.particles), 0.7 * spread(t.particles));
}

TEST(MclLocalizerTest, AModelSetFromOutsideIsNeverSwitched) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MclParams p = TrackingParams(MakePose(3, 2, 0, 0, 0, 0));
  p.converged = ConvergedSwitch{};
  p.converged->max_spread_m = 100.0;  // would switch after the first update
  std::vector<std::vector<LaserScan>> calls;
  MclLocalizer mcl(map, p, std::make_unique<RecordingModel>(&calls));
  const DriveResult r = Drive(mcl, *map, 30, MakePose(3, 2, 0, 0, 0, 0));
  EXPECT_GT(calls.size(), 5u);  // the recording model saw every update
  // Drive() drained the diagnostics: look at the ones it collected, one per update.
  ASSERT_EQ(r.diagnostics.size(), calls.size());
  for (const auto& d : r.diagnostics) EXPECT_FALSE(d.converged_model);
}

// The BoxWorldMap room's shape as an MLS map at 0.1 m (the distance field needs an MLS or elevation map): a
// 10 x 8 m floor at z = 0, 2.5 m walls 0.2 m thick, and a block that breaks the symmetry.
std::shared_ptr<const MlsMap> MlsRoom() {
  MapGrid grid;
  grid.cell_m = 0.1;
  grid.cols = 100;
  grid.rows = 80;
  std::vector<std::vector<MlsPatch>> cells(grid.NumCells());
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.cols; ++i) {
      float top = 0.0f;
      if (i < 2 || j < 2 || i >= 98 || j >= 78) top = 2.5f;
      if (i >= 75 && i < 85 && j >= 55 && j < 65) top = 1.5f;
      cells[grid.Index(i, j)] = {MlsPatch{top, top, 0.0f}};
    }
  return std::make_shared<const MlsMap>(MlsMap::FromCells(grid, MlsMapParams{}, cells));
}

TEST(MclLocalizerTest, TracksTheLoopWithTheLikelihoodFieldModelForTheWholeRun) {
  const auto map = MlsRoom();
  const Eigen::Isometry3d start = MakePose(3, 2, 0, 0, 0, 0);
  MclParams p = TrackingParams(start);
  LikelihoodFieldModelParams f;
  f.sigma_m = 0.2;
  f.log_likelihood_scale = 1.0;
  f.max_beams = 30;
  f.field.resolution_m = 0.1;
  f.field.truncation_m = 1.0;
  p.field = f;
  MclLocalizer mcl(map, p);
  const DriveResult r = Drive(mcl, *map, 200, start);
  ASSERT_GT(r.diagnostics.size(), 60u);
  // The field model weighed every update: its expectation, not the beam model's, is what the health read.
  const double expected = ExpectedEndpointLogLikelihood(f, 40.0, f.field.truncation_m);
  for (std::size_t i = 2; i < r.diagnostics.size(); ++i) {
    const UpdateDiagnostics& d = r.diagnostics[i];
    EXPECT_NEAR(d.expected_beam_log_likelihood, expected, 1e-9) << "update " << i;
    EXPECT_EQ(d.status, EstimateStatus::kTracking) << "update " << i << " hit share " << d.hit_share;
    EXPECT_GT(d.hit_share, 0.8) << "update " << i;
  }
  ASSERT_TRUE(r.estimate.valid);
  EXPECT_LT((r.estimate.T_world_base.translation() - r.truth.translation()).norm(), 0.2);
  const double yaw_err = WrapAngle(RpyFromRotation(r.estimate.T_world_base.linear()).yaw_rad -
                                   RpyFromRotation(r.truth.linear()).yaw_rad);
  EXPECT_LT(std::abs(yaw_err), DegToRad(3));
}

TEST(MclLocalizerTest, TheWholeRunFieldModelExcludesModelSwitches) {
  auto key_of = [](const MclParams& p) {
    try {
      p.ValidateOrThrow();
    } catch (const InputError& e) {
      return e.key() + ": " + e.reason();
    }
    return std::string("none");
  };
  MclParams p = TrackingParams(MakePose(3, 2, 0, 0, 0, 0));
  p.field = LikelihoodFieldModelParams{};
  EXPECT_EQ(key_of(p), "none");
  MclParams q = p;
  q.converged = ConvergedSwitch{};
  EXPECT_NE(key_of(q).find("converged"), std::string::npos);
  q = p;
  q.init = MclParams::InitMode::kGlobal;
  q.field_start = FieldStart{};
  EXPECT_NE(key_of(q).find("field_start"), std::string::npos);
  q = p;
  q.recovery = KidnapRecovery{};
  EXPECT_EQ(key_of(q), "none");  // the search then uses the field model
  q.recovery->beam = BeamModelParams{};
  EXPECT_NE(key_of(q).find("recovery.beam"), std::string::npos);
  q = p;
  q.field->sigma_m = 0.0;
  EXPECT_NE(key_of(q).find("sigma_m"), std::string::npos);
}

}  // namespace
}  // namespace simloc

namespace simloc {
namespace {

// Scans as the pan/tilt unit stamps them: sweep_index k / per_sweep (or -1), request id 7, odometry 0.01 m each.
void DriveSweeping(MclLocalizer& mcl, int scans, int per_sweep) {
  for (int k = 0; k < scans; ++k) {
    Odometry o;
    o.stamp_s = 0.1 * k;
    o.T_odom_base = MakePose(0.01 * k, 0, 0, 0, 0, 0);
    mcl.OnOdometry(o);
    LaserScan scan;
    scan.stamp_s = o.stamp_s;
    scan.request_id = 7;
    scan.sweep_index = per_sweep > 0 ? k / per_sweep : -1;
    mcl.OnLaserScan(scan);
  }
}

MclParams SweepTriggerParams(int max_scans) {
  MclParams p = TrackingParams(MakePose(3, 2, 0, 0, 0, 0));
  p.update_trigger = MclParams::UpdateTrigger::kSweep;
  p.max_scans_per_update = max_scans;
  return p;
}

TEST(MclLocalizerTest, SweepTriggerUpdatesOncePerHalfSweepWithAllItsScans) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const MclParams p = SweepTriggerParams(100);
  std::vector<std::vector<LaserScan>> calls;
  MclLocalizer mcl(map, p, std::make_unique<RecordingModel>(&calls));
  // 4 half-sweeps of 6 scans, then the first scan of a fifth: four updates, none by distance (0.24 m driven).
  DriveSweeping(mcl, 25, 6);
  ASSERT_EQ(calls.size(), 4u);
  for (int u = 0; u < 4; ++u) {
    ASSERT_EQ(calls[u].size(), 6u) << "update " << u;
    for (int s = 0; s < 6; ++s) {
      EXPECT_EQ(calls[u][s].sweep_index, u);
      EXPECT_NEAR(calls[u][s].stamp_s, 0.1 * (6 * u + s), 1e-12);
    }
  }
}

TEST(MclLocalizerTest, SweepThinningKeepsBothEndsOfTheSweep) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MclParams p = SweepTriggerParams(2);
  for (int cap : {2, 3, 5, 8}) {
    p.max_scans_per_update = cap;
    std::vector<std::vector<LaserScan>> calls;
    MclLocalizer mcl(map, p, std::make_unique<RecordingModel>(&calls));
    DriveSweeping(mcl, 41, 20);  // half-sweeps 0 and 1 complete
    ASSERT_EQ(calls.size(), 2u) << "cap " << cap;
    for (int u = 0; u < 2; ++u) {
      const auto& c = calls[u];
      ASSERT_LE(c.size(), static_cast<std::size_t>(cap)) << "cap " << cap;
      ASSERT_GE(c.size(), 2u);
      EXPECT_NEAR(c.front().stamp_s, 0.1 * (20 * u), 1e-12) << "cap " << cap;       // first scan of the sweep
      EXPECT_NEAR(c.back().stamp_s, 0.1 * (20 * u + 19), 1e-12) << "cap " << cap;   // and its last
      for (std::size_t s = 0; s < c.size(); ++s) EXPECT_EQ(c[s].sweep_index, u);
      for (std::size_t s = 1; s < c.size(); ++s) EXPECT_LT(c[s - 1].stamp_s, c[s].stamp_s);
    }
  }
}

TEST(MclLocalizerTest, SweepTriggerFallsBackToMotionWhenTheTiltDoesNotSweep) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MclParams p = SweepTriggerParams(2);
  std::vector<std::vector<LaserScan>> calls;
  MclLocalizer mcl(map, p, std::make_unique<RecordingModel>(&calls));
  DriveSweeping(mcl, 46, 0);  // 0.45 m, never sweeping: the first scan, then every 0.15 m
  EXPECT_EQ(calls.size(), 4u);
  p.max_scans_per_update = 1;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
}

// The passive policies decide once and keep their request (and its id) while nothing changes.
TEST(MclLocalizerTest, PassiveRequestKeepsItsIdAcrossUpdates) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MclParams p = TrackingParams(MakePose(3, 2, 0, 0, 0, 0));
  p.sensing = SensingRequest{};
  p.sensing.sweep = TiltSweep{0.0, DegToRad(-45), DegToRad(30), -1};
  MclLocalizer mcl(map, p);
  const SensingRequest first = mcl.NextRequest();
  EXPECT_NE(first.id, 0u);
  ASSERT_TRUE(first.sweep.has_value());
  EXPECT_EQ(first.sweep->to_rad, DegToRad(-45));
  EXPECT_FALSE(first.tilt_rad.has_value());
  const DriveResult r = Drive(mcl, *map, 30, MakePose(3, 2, 0, 0, 0, 0));
  ASSERT_GT(r.diagnostics.size(), 5u);
  EXPECT_EQ(mcl.NextRequest().id, first.id);
}

// Health: the status from the data alone. The loop from (6, 1) stays clear of the room's blocks.
int FirstUpdateWith(const std::vector<UpdateDiagnostics>& d, EstimateStatus status, int from = 0) {
  for (std::size_t i = static_cast<std::size_t>(from); i < d.size(); ++i)
    if (d[i].status == status) return static_cast<int>(i);
  return -1;
}

TEST(MclLocalizerHealthTest, ACorrectRunStaysTrackingAfterTheFirstUpdates) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const Eigen::Isometry3d start = MakePose(6, 1, 0, 0, 0, 0);
  MclLocalizer mcl(map, TrackingParams(start));
  const DriveResult r = Drive(mcl, *map, 200, start);
  ASSERT_GT(r.diagnostics.size(), 60u);
  for (std::size_t i = 2; i < r.diagnostics.size(); ++i) {
    const UpdateDiagnostics& d = r.diagnostics[i];
    EXPECT_EQ(d.status, EstimateStatus::kTracking)
        << "update " << i << ": mean " << d.mean_beam_log_likelihood << " expected " << d.expected_beam_log_likelihood
        << " hit share " << d.hit_share << " spread " << d.spread_m << " hypotheses " << d.hypotheses;
    EXPECT_GT(d.hit_share, 0.8) << "update " << i << " beams " << d.beams << " mean " << d.mean_beam_log_likelihood;
    EXPECT_EQ(d.hypotheses, 1);
  }
  EXPECT_EQ(r.estimate.status, EstimateStatus::kTracking);
}

TEST(MclLocalizerHealthTest, ScansFromAnotherMapAreLostWithinAFewUpdates) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const BoxWorldMap other = BoxWorldMap::PillarHall();
  const Eigen::Isometry3d start = MakePose(6, 1, 0, 0, 0, 0);
  MclLocalizer mcl(map, TrackingParams(start));
  DriveOptions o;
  o.scan_map = &other;
  const DriveResult r = Drive(mcl, *map, 60, start, o);
  ASSERT_GT(r.diagnostics.size(), 15u);
  const int lost = FirstUpdateWith(r.diagnostics, EstimateStatus::kLost);
  ASSERT_GE(lost, 0);
  EXPECT_LE(lost, 4);
  for (std::size_t i = static_cast<std::size_t>(lost); i < r.diagnostics.size(); ++i)
    EXPECT_EQ(r.diagnostics[i].status, EstimateStatus::kLost)
        << "update " << i << " mean " << r.diagnostics[i].mean_beam_log_likelihood << " expected "
        << r.diagnostics[i].expected_beam_log_likelihood << " hit share " << r.diagnostics[i].hit_share << " spread "
        << r.diagnostics[i].spread_m;
  EXPECT_EQ(r.estimate.status, EstimateStatus::kLost);
  // The estimate itself is still there: status is an output, not a change of the filter.
  EXPECT_TRUE(r.estimate.valid);
}

TEST(MclLocalizerHealthTest, AKidnappedRobotIsLost) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const Eigen::Isometry3d start = MakePose(6, 1, 0, 0, 0, 0);
  MclLocalizer mcl(map, TrackingParams(start));
  DriveOptions o;
  o.kidnap_at = 45;  // 15 updates in
  o.kidnap_to = MakePose(15, 6, 0, 0, 0, 2.0);
  const DriveResult r = Drive(mcl, *map, 90, start, o);
  // Updates every third scan: scan 45 is update 15.
  ASSERT_GT(r.diagnostics.size(), 25u);
  for (int i = 2; i < 15; ++i) EXPECT_EQ(r.diagnostics[i].status, EstimateStatus::kTracking) << "update " << i;
  const int lost = FirstUpdateWith(r.diagnostics, EstimateStatus::kLost);
  ASSERT_GE(lost, 15);
  EXPECT_LE(lost, 15 + 4);
  EXPECT_EQ(r.diagnostics.back().status, EstimateStatus::kLost);
}

// While the particles hold the pose and its twin under the half turn (two hypotheses, or a spread over 0.5 m),
// the status is uncertain, never tracking.
// (The filter itself keeps both twins for about ten updates here, then resampling noise lets one of them die
// out: that is particle deprivation, which the status cannot see; docs/localizer.md, Known limits.)
TEST(MclLocalizerHealthTest, ASymmetricRoomAfterAGlobalStartIsUncertainWhileBothTwinsLive) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::SymmetricRoom());
  // The tempered global model with annealing, as the global scenarios use, so both twins survive a while.
  MclParams p = GlobalParams();
  p.beam.sigma_m = 0.4;
  p.beam.log_likelihood_scale = 0.2;
  p.filter.anneal = AnnealParams{true, 0.05, 1.0, 0.5};
  MclLocalizer mcl(map, p);
  const DriveResult r = Drive(mcl, *map, 150, MakePose(2, 5, 0, 0, 0, 0));
  ASSERT_GT(r.diagnostics.size(), 40u);
  int with_twins = 0;
  for (std::size_t i = 0; i < r.diagnostics.size(); ++i) {
    const UpdateDiagnostics& d = r.diagnostics[i];
    if (i < 8) {
      EXPECT_EQ(d.status, EstimateStatus::kUncertain) << "update " << i;
    }
    if (d.hypotheses >= 2 || d.spread_m > 0.5) {
      ++with_twins;
      EXPECT_EQ(d.status, EstimateStatus::kUncertain) << "update " << i << " spread " << d.spread_m;
    }
  }
  EXPECT_GE(with_twins, 5);
}

TEST(MclLocalizerHealthTest, AGlobalStartInAnAsymmetricRoomEndsTracking) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MclLocalizer mcl(map, GlobalParams());
  const DriveResult r = Drive(mcl, *map, 150, MakePose(3, 2, 0, 0, 0, 0));  // as GlobalLocalizationInTheRoom
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics.back().status, EstimateStatus::kTracking);
}

// Kidnap recovery (KidnapRecovery): the kidnap of AKidnappedRobotIsLost, with the recovery on. On `lost` 8,000
// particles over the whole room join the 300; the set then finds the robot again, shrinks back to 300, and
// the health returns to tracking.
TEST(MclLocalizerRecoveryTest, AKidnappedRobotIsFoundAgainAndTheSetShrinksBack) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const Eigen::Isometry3d start = MakePose(6, 1, 0, 0, 0, 0);
  MclParams p = TrackingParams(start);
  KidnapRecovery k;
  k.particles = 8000;
  p.recovery = k;
  MclLocalizer mcl(map, p);
  DriveOptions o;
  o.kidnap_at = 45;
  o.kidnap_to = MakePose(15, 6, 0, 0, 0, 2.0);
  const DriveResult r = Drive(mcl, *map, 240, start, o);
  const int lost = FirstUpdateWith(r.diagnostics, EstimateStatus::kLost);
  ASSERT_GE(lost, 15);
  EXPECT_LE(lost, 15 + 4);
  EXPECT_GE(mcl.recoveries_started(), 1);
  // The search ran (the grown set is seen after the update that started it) and ended.
  bool searched = false;
  for (const UpdateDiagnostics& d : r.diagnostics) searched |= d.recovery_search.value_or(false);
  EXPECT_TRUE(searched);
  EXPECT_FALSE(mcl.recovering());
  EXPECT_EQ(r.particles.size(), 300u);
  EXPECT_LT((r.estimate.T_world_base.translation() - r.truth.translation()).head<2>().norm(), 0.5);
  EXPECT_EQ(r.estimate.status, EstimateStatus::kTracking);
  // Tracking again for the last 20 updates.
  for (std::size_t i = r.diagnostics.size() - 20; i < r.diagnostics.size(); ++i)
    EXPECT_EQ(r.diagnostics[i].status, EstimateStatus::kTracking) << "update " << i;
}

// Without the kidnap the health never says lost, so the recovery never acts: the run is the same to the bit.
TEST(MclLocalizerRecoveryTest, ATrackingRunIsUnchangedByTheRecovery) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const Eigen::Isometry3d start = MakePose(6, 1, 0, 0, 0, 0);
  MclParams p = TrackingParams(start);
  MclLocalizer plain(map, p);
  p.recovery = KidnapRecovery{};
  MclLocalizer with(map, p);
  const DriveResult a = Drive(plain, *map, 150, start), b = Drive(with, *map, 150, start);
  EXPECT_EQ(with.recoveries_started(), 0);
  EXPECT_EQ(a.particles.x_m, b.particles.x_m);
  EXPECT_EQ(a.particles.yaw_rad, b.particles.yaw_rad);
  EXPECT_EQ(a.particles.log_weight, b.particles.log_weight);
}

TEST(MclLocalizerRecoveryTest, BadParametersAreInputErrors) {
  auto bad = [](auto change) {
    MclParams p;
    KidnapRecovery k;
    change(k);
    p.recovery = k;
    EXPECT_THROW(p.ValidateOrThrow(), InputError);
  };
  bad([](KidnapRecovery& k) { k.particles = 0; });
  bad([](KidnapRecovery& k) { k.max_spread_m = 0; });
  bad([](KidnapRecovery& k) { k.max_spread_m = std::numeric_limits<double>::infinity(); });
  bad([](KidnapRecovery& k) { k.max_updates = 0; });
  bad([](KidnapRecovery& k) { k.retry_after_updates = -1; });
  bad([](KidnapRecovery& k) { k.region = MapBounds{1, 0, 0, 1}; });
  bad([](KidnapRecovery& k) { k.radius_m = -1.0; });
  bad([](KidnapRecovery& k) {
    k.region = MapBounds{0, 0, 1, 1};
    k.radius_m = 3.0;
  });
  bad([](KidnapRecovery& k) { k.anneal.min_gain = 0; });
  MclParams ok;
  ok.recovery = KidnapRecovery{};
  EXPECT_NO_THROW(ok.ValidateOrThrow());
}

}  // namespace
}  // namespace simloc
