// The coarse-to-fine localizer's closed loop in the test room: it asks for an image when the filter fails (the
// trigger), not while the health signal says tracking (unless told to), never more often than the cooldown
// allows and never while an image or an injection is pending; the answer's pointed particles are injected
// after the latency, counted at the update that first weighs them, and bring a kidnapped filter back.
#include "localizer/mcl/coarse_to_fine_localizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/place_recognition/place_database.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc {
namespace {

using testing::BoxWorldMap;

constexpr int kW = 320, kH = 240;
constexpr int kParticles = 300;

// Optical frame: z along the base's x, x to its right, y down; 0.3 m up.
Eigen::Isometry3d TBaseCamera() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T.translation() = Eigen::Vector3d(0, 0, 0.3);
  return T;
}

// A picture of random shapes, different for every place, with a constant depth of 3 m.
Image Picture(int place, double stamp_s = 0.0) {
  cv::Mat rgb(kH, kW, CV_8UC3, cv::Scalar(128, 128, 128));
  std::mt19937 rng(place + 17);
  for (int i = 0; i < 40; ++i) {
    const cv::Point c(static_cast<int>(rng() % kW), static_cast<int>(rng() % kH));
    const cv::Scalar col(rng() % 256, rng() % 256, rng() % 256);
    if (i % 2) cv::circle(rgb, c, 5 + static_cast<int>(rng() % 20), col, -1);
    else cv::rectangle(rgb, c, c + cv::Point(8 + static_cast<int>(rng() % 30), 8 + static_cast<int>(rng() % 30)), col, -1);
  }
  Image im;
  im.stamp_s = stamp_s;
  im.intrinsics.width_px = kW;
  im.intrinsics.height_px = kH;
  im.intrinsics.fx_px = im.intrinsics.fy_px = 250;
  im.intrinsics.cx_px = (kW - 1) / 2.0;
  im.intrinsics.cy_px = (kH - 1) / 2.0;
  im.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  im.depth_m.assign(static_cast<std::size_t>(kW) * kH, 3.0f);
  im.T_base_camera = TBaseCamera();
  return im;
}

// Database places: the robot's base poses where each picture was taken.
const std::vector<Eigen::Isometry3d>& Places() {
  static const std::vector<Eigen::Isometry3d> p = {MakePose(3, 2, 0, 0, 0, 0), MakePose(10, 7, 0, 0, 0, 1.0),
                                                   MakePose(17, 12, 0, 0, 0, -2.0), MakePose(6, 11, 0, 0, 0, 3.0)};
  return p;
}

std::shared_ptr<const PlaceDatabase> Database() {
  PlaceDatabaseParams p;
  p.features.max_features = 300;
  p.vocabulary.words = 64;
  p.vocabulary.max_train_descriptors = 5000;
  PlaceDatabaseBuilder b(p);
  for (std::size_t i = 0; i < Places().size(); ++i) b.Add(Picture(static_cast<int>(i)), Places()[i] * TBaseCamera());
  return std::make_shared<const PlaceDatabase>(b.Finish());
}

MclParams Params(bool global) {
  MclParams p;
  p.filter.num_particles = kParticles;
  p.filter.seed = 7;
  p.filter.terrain.use_imu_attitude = false;
  p.beam.max_beams = 20;
  p.init = global ? MclParams::InitMode::kGlobal : MclParams::InitMode::kTracking;
  p.T_world_base_init = Places()[0];
  p.sensing.tilt_rad = DegToRad(-3);
  return p;
}

struct DriveResult {
  std::vector<UpdateDiagnostics> diagnostics;
  std::vector<int> request_updates;  // the update index after which each image was asked for
  std::vector<EstimateStatus> request_status;
  Eigen::Isometry3d truth;
};

// What the camera sees at a base pose: the picture of a database place within 1 m, else a blank wall (no
// features: the recognition fails).
Image View(const Eigen::Isometry3d& T_world_base, double stamp_s) {
  for (std::size_t i = 0; i < Places().size(); ++i)
    if ((Places()[i].translation() - T_world_base.translation()).norm() < 1.0) return Picture(static_cast<int>(i), stamp_s);
  Image blank = Picture(0, stamp_s);
  std::fill(blank.rgb.begin(), blank.rgb.end(), uint8_t{128});
  return blank;
}

// 0.05 m per scan, turning at the corners (an update every 3 scans). At scan `kidnap_at` the robot jumps to
// `kidnap_to`. Each image request is answered at once with the View of the true pose (or never: answer false).
DriveResult Drive(CoarseToFineLocalizer& loc, const Map& map, int scans, Eigen::Isometry3d truth, bool answer,
          int kidnap_at = -1, const Eigen::Isometry3d& kidnap_to = Eigen::Isometry3d::Identity()) {
  std::mt19937_64 rng(99);
  Eigen::Isometry3d odom = Eigen::Isometry3d::Identity();
  DriveResult out;
  uint64_t last_id = 0;
  for (int k = 0; k < scans; ++k) {
    const double turn = (k % 60 == 59) ? std::numbers::pi / 2 : 0.0;
    if (k == kidnap_at) truth = kidnap_to;
    truth = truth * MakePose(0.05, 0, 0, 0, 0, turn);
    odom = odom * MakePose(0.051, 0.0005, 0, 0, 0, turn * 1.02);
    Odometry o;
    o.stamp_s = 0.1 * k;
    o.T_odom_base = odom;
    loc.OnOdometry(o);
    loc.OnLaserScan(testing::SimulateScan(map, truth, MakePose(0.1, 0, 0.5, 0, 0, 0), &rng, 0.1 * k));
    auto d = loc.TakeDiagnostics();
    out.diagnostics.insert(out.diagnostics.end(), d.begin(), d.end());
    const SensingRequest r = loc.NextRequest();
    if (r.capture_image && r.id != last_id) {
      last_id = r.id;
      out.request_updates.push_back(out.diagnostics.back().update_index);
      out.request_status.push_back(out.diagnostics.back().status);
      if (answer) {
        Image im = View(truth, 0.1 * k);
        im.request_id = r.id;
        loc.OnImage(im);
      }
    }
  }
  out.truth = truth;
  return out;
}

int InjectedTotal(const DriveResult& r, int* events = nullptr) {
  int total = 0, n = 0;
  for (const UpdateDiagnostics& d : r.diagnostics)
    if (d.particles_injected) {
      total += *d.particles_injected;
      ++n;
    }
  if (events) *events = n;
  return total;
}

TEST(CoarseToFineLocalizerTest, GlobalStartAsksForAnImageAtOnceAndInjectsNMinusEssAfterTheLatency) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  CoarseToFineParams c;
  c.latency_s = 0.25;  // the answer comes at the scan of the request: injected 3 scans (one update) later
  CoarseToFineLocalizer loc(map, Params(true), c, Database());
  const DriveResult r = Drive(loc, *map, 12, Places()[0], true);
  ASSERT_GE(r.diagnostics.size(), 4u);
  // One of the first two updates of a uniform set (not tracking, ESS < 0.5 N) asks.
  ASSERT_FALSE(r.request_updates.empty());
  const int k = r.request_updates[0];
  ASSERT_LE(k, 1);
  ASSERT_EQ(r.diagnostics[k].update_index, k);
  EXPECT_NE(r.diagnostics[k].status, EstimateStatus::kTracking);
  EXPECT_LT(r.diagnostics[k].effective_sample_size, 0.5 * kParticles);
  EXPECT_EQ(loc.recognitions_failed(), 0);
  EXPECT_GE(loc.injections(), 1);
  // Counted at the update that first weighs them, the next one; N - ESS of the asking update.
  EXPECT_FALSE(r.diagnostics[k].particles_injected.has_value());
  ASSERT_TRUE(r.diagnostics[k + 1].particles_injected.has_value());
  EXPECT_NEAR(*r.diagnostics[k + 1].particles_injected, kParticles - r.diagnostics[k].effective_sample_size, 1.0);
  // The pointed particles sit at the true place, so the estimate is there right away.
  EXPECT_LT((loc.Estimate().T_world_base.translation() - r.truth.translation()).head<2>().norm(), 0.5);
}

TEST(CoarseToFineLocalizerTest, NoImageWhileAnImageIsPendingAndNeverMoreOftenThanTheCooldown) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  {  // Never answered: one request, then none (awaiting the image).
    CoarseToFineLocalizer loc(map, Params(true), CoarseToFineParams{}, Database());
    const DriveResult r = Drive(loc, *map, 45, Places()[0], false);
    EXPECT_EQ(r.request_updates.size(), 1u);
    EXPECT_EQ(loc.images_requested(), 1);
    EXPECT_EQ(loc.injections(), 0);
  }
  {  // Always asked (ESS test always true, tracking not gated), always answered: every `min_updates_between`.
    CoarseToFineParams c;
    c.trigger.ess_fraction = 1.0;
    c.trigger.while_tracking = true;
    c.trigger.min_updates_between = 4;
    c.latency_s = 0.0;
    CoarseToFineLocalizer loc(map, Params(false), c, Database());
    const DriveResult r = Drive(loc, *map, 100, Places()[0], true);
    ASSERT_GE(r.request_updates.size(), 5u);
    for (std::size_t i = 1; i < r.request_updates.size(); ++i)
      EXPECT_EQ(r.request_updates[i] - r.request_updates[i - 1], 4) << i;
    EXPECT_EQ(loc.images_requested(), static_cast<int>(r.request_updates.size()));
    int events = 0;
    InjectedTotal(r, &events);
    EXPECT_EQ(events, loc.injections());
  }
}

TEST(CoarseToFineLocalizerTest, GoodTrackingAsksForNoImageUnlessTheHealthGateIsOff) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  CoarseToFineParams gated;
  gated.trigger.ess_fraction = 1.0;  // the ESS test alone would ask after every cooldown
  CoarseToFineLocalizer a(map, Params(false), gated, Database());
  const DriveResult ra = Drive(a, *map, 100, Places()[0], true);
  int tracking_updates = 0;
  for (const UpdateDiagnostics& d : ra.diagnostics) tracking_updates += d.status == EstimateStatus::kTracking;
  ASSERT_GT(tracking_updates, 20);  // the set-up tracks
  for (EstimateStatus s : ra.request_status) EXPECT_NE(s, EstimateStatus::kTracking);
  EXPECT_LE(ra.request_updates.size(), 2u);

  CoarseToFineParams open = gated;
  open.trigger.while_tracking = true;
  CoarseToFineLocalizer b(map, Params(false), open, Database());
  const DriveResult rb = Drive(b, *map, 100, Places()[0], true);
  EXPECT_GT(rb.request_updates.size(), 5u);
}

TEST(CoarseToFineLocalizerTest, AKidnapMakesTheHealthLostAndTheInjectionBringsTheFilterBack) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  CoarseToFineLocalizer loc(map, Params(false), CoarseToFineParams{}, Database());
  // Kidnapped at scan 90 to place 1 (less 0.05 m, the step of that scan).
  const Eigen::Isometry3d to = Places()[1] * MakePose(-0.05, 0, 0, 0, 0, 0);
  const DriveResult r = Drive(loc, *map, 90 + 45, Places()[0], true, 90, to);
  bool lost_before_request = false;
  for (std::size_t i = 0; i < r.request_updates.size(); ++i)
    lost_before_request = lost_before_request || r.request_status[i] == EstimateStatus::kLost;
  EXPECT_TRUE(lost_before_request);
  EXPECT_GE(loc.injections(), 1);
  EXPECT_LT((loc.Estimate().T_world_base.translation() - r.truth.translation()).head<2>().norm(), 0.5);
}

TEST(CoarseToFineLocalizerTest, BadTriggerParamsThrowInputError) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  CoarseToFineParams c;
  c.trigger.min_updates_between = 0;
  EXPECT_THROW(CoarseToFineLocalizer(map, Params(true), c, Database()), InputError);
  c = CoarseToFineParams{};
  c.trigger.ess_fraction = 1.5;
  EXPECT_THROW(CoarseToFineLocalizer(map, Params(true), c, Database()), InputError);
}

}  // namespace
}  // namespace simloc
